/* What every C block of docs/integration.md is compiled after (doc_code.h, test_doc_code.cpp): the C
 * interface alone, as a C11 program sees it, and the C test's image helpers (tests/integration/c_api), which
 * the page's excerpt of that test uses. */
#ifndef CHARCOAL_TESTS_DOCS_DOC_CODE_PRELUDE_C_H
#define CHARCOAL_TESTS_DOCS_DOC_CODE_PRELUDE_C_H

#include "../integration/c_api/image.h"

#include <charcoal/charcoal_c.h>

#include <stdio.h>

#endif
