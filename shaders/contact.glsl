// The contact accents (Params::contact; docs/drawing.md, "Contact accents"): where one form meets another -
// an object standing on the floor, a head on its neck, a chair's seat against its back - a draughtsman puts
// the darkest dark of the passage and lets it soften away from the contact; it is what sets an object on
// the ground rather than beside it (blind panel 27: "the cast shadow darkest where each object meets the
// floor, softening away"; panel 29 put the accents first in eight of nine rankings).
//
// Found in the view depth: the inverse depth is linear across any plane, so its second difference between
// two taps either side of the pixel is 0 on a plane (a receding floor, a wall), positive where the pixel
// lies in a hollow as the camera sees it (the crease where a box stands on the floor) and negative on a
// ridge. Summed over four directions at three reaches (kContactReach and fractions of it), the near ones
// weighing most, it is darkest in the crease and fades from it. Left out:
//   * a tap pair across a silhouette (a relative depth step of more than kContactStep: the wall behind a
//     sphere), so an occluding contour casts no halo, and one reaching past the frame's edge;
//   * a crease of the ground alone (the floor meeting the wall), which the judges of the issue's prototype
//     asked not to see ruled across the page;
//   * a subject's own foot beside the ground takes kOwnFoot of it (its base darkens a little, the ground
//     round it most);
//   * a hollow within the subject (a face's eye sockets; without object IDs, any hollow of the subject,
//     as one object cannot be told from two touching) is returned apart, for the caller to weigh by
//     kSelfHollow and to keep out of the lights: the lights stay bare paper (the article's closure), where
//     a contact is dark even in the light.
// Evaluated at the tone abstraction's reduced resolution (tone_abstraction_rows.frag), where it darkens the
// intensity the abstraction blurs, so it is soft, and upsampled with its edge-stops, so it keeps to its side
// of a silhouette.
// Needs: gbuffer_decode.glsl, figure_ground.glsl (focusDepth, groundnessAt), drawing, pc.

// The outer reach, pixels of a 1080-line image; the inner rings reach 1/8 and 3/8 of it (and a pixel more).
const float kContactReach = 48.0;
const float kContactStep = 0.12;
// The hollow's ramp: from kContactNoise (above the rounding of a half-float depth: three values of 11 bits
// differ by about 0.0015) over kContactRamp per pixel of reach (a crease's second difference grows with the
// reach across it).
const float kContactNoise = 0.002, kContactRamp = 0.0009;
const float kSelfHollow = 0.3, kOwnFoot = 0.3;

// The accent at a pixel: x a contact's, y a hollow's within the subject, each 0 to 1.
vec2 contactAccent(ivec2 pixel) {
    if (!kHasViewDepth) return vec2(0.0);
    float z = decodeViewDepth(pixel);
    if (z <= 0.0) return vec2(0.0);
    float focus = focusDepth();
    float id = decodeObjectId(pixel), subject = 1.0 - groundnessAt(pixel, z, focus);
    ivec2 last = ivec2(pc.frame.yz) - 1;
    vec2 hollow = vec2(0.0);
    float weights = 0.0;
    for (int k = 0; k < 12; ++k) {
        int ring = k / 4, direction = k % 4;
        float reach = kContactReach * drawing.hand.w * (ring == 0 ? 0.125 : ring == 1 ? 0.375 : 1.0) + 1.0;
        vec2 unit = direction == 0   ? vec2(1.0, 0.0)
                    : direction == 1 ? vec2(0.0, 1.0)
                    : direction == 2 ? vec2(0.7071, 0.7071)
                                     : vec2(0.7071, -0.7071);
        ivec2 o = ivec2(round(unit * reach));
        ivec2 a = clamp(pixel + o, ivec2(0), last), b = clamp(pixel - o, ivec2(0), last);
        float za = decodeViewDepth(a), zb = decodeViewDepth(b);
        float w = ring == 0 ? 1.0 : ring == 1 ? 0.6 : 0.35;
        weights += w;
        // A tap clamped to the frame's edge is not where the difference needs it: a plane receding to the
        // edge would read as a hollow. Off the surface, nothing to compare.
        if (a != pixel + o || b != pixel - o || za <= 0.0 || zb <= 0.0) continue;
        float ia = z / za, ib = z / zb;
        float across = 1.0 - smoothstep(0.5 * kContactStep, kContactStep, max(abs(ia - 1.0), abs(ib - 1.0)));
        // A contact: on the ground beside a subject (the floor round a box's foot), fully; on a subject
        // beside another object (a head on its neck), fully; on a subject's own foot beside the ground, by
        // kOwnFoot; a crease of the ground alone, not at all. Else a hollow within the subject.
        float ga = groundnessAt(a, za, focus), gb = groundnessAt(b, zb, focus);
        bool otherA = kHasObjectId && abs(decodeObjectId(a) - id) > 0.5;
        bool otherB = kHasObjectId && abs(decodeObjectId(b) - id) > 0.5;
        float onSubject = max(otherA ? 1.0 - ga : 0.0, otherB ? 1.0 - gb : 0.0);
        float contact = subject <= 0.5        ? 1.0 - min(ga, gb)
                        : onSubject > 0.5     ? 1.0
                        : max(ga, gb) > 0.5   ? kOwnFoot
                                              : 0.0;
        float within = subject > 0.5 && contact == 0.0 ? 1.0 : 0.0;
        float found = w * across * smoothstep(kContactNoise, kContactNoise + kContactRamp * reach, ia + ib - 2.0);
        hollow += found * vec2(contact, within);
    }
    return hollow / weights;
}
