// Params for tests of one stage of the pass rather than of the drawing's look (docs/drawing.md): the
// coherent model's layers turned off where a test means to see the stage beneath them.
#pragma once

#include "charcoal/params.h"

namespace charcoal::testing {

// The intensity drawn as the G-buffer holds it: the manual key, white 1, black 0, a linear curve (the
// article's, so a test can set a tone through (ambient + I) * oversaturation and alpha).
inline Params asLit(Params p = {}) {
    p.key = KeyMode::Manual;
    p.whitePoint = 1.0f;
    p.blackPoint = 0.0f;
    p.keyGamma = 1.0f;
    return p;
}

// The coherent grain alone, on its tone: as lit, without the drawing's marks, lines, ground and accents.
inline Params grainAlone(Params p = {}) {
    p = asLit(p);
    p.marks = 0.0f;
    p.lineWeight = 0.0f;
    p.groundLift = 0.0f;
    p.groundTone = 0.0f;
    p.contact = 0.0f;
    return p;
}

// On the article's white page with black ink, so that a pixel's grey is the drawing's tone (1 the paper):
// what the tests of the drawing's structure measure. Params{}' cream page is the paper tests' own
// (test_paper.cpp).
inline Params onWhitePage(Params p = {}) {
    p.inkColor = kArticleInkColor;
    p.paperColor = kArticlePaperColor;
    return p;
}

} // namespace charcoal::testing
