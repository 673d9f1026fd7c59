// The drawing's parameter block (shared/drawing_params.h), at the binding after the charcoal pass's images:
// declared once for the passes that read it (charcoal.frag and the tone abstraction's first pass, whose
// intensity is keyed as the charcoal pass's is).
#include "shared/drawing_params.h"

layout(set = 0, binding = kBindingDrawing, std140) uniform Drawing { DrawingUniforms drawing; };
