/* What every C block of docs/integration.md is compiled after (doc_code.h, test_doc_code.cpp): the C
 * interface alone, as a C11 program sees it, and the two helpers of tests/integration/c_api/main.c the
 * page's excerpt of it uses. */
#ifndef CHARCOAL_TESTS_DOCS_DOC_CODE_PRELUDE_C_H
#define CHARCOAL_TESTS_DOCS_DOC_CODE_PRELUDE_C_H

#include <charcoal/charcoal_c.h>

#include <stdio.h>

typedef struct Image {
    VkImage image;
    VkImageView view;
    VkDeviceMemory memory;
    VkFormat format;
    VkImageUsageFlags usage;
} Image;

charcoal_input_image asInput(const Image* image);

#endif
