// offline/exr/figure_ground.h — figure and ground from an EXR file's object IDs (docs/drawing.md, "Figure
// and ground"): which objects are the ground a draughtsman lets go (the floor, the wall, the sky) and which
// the subject.
//
// IDs come as floats: Blender's IndexOB or IndexMA (small whole numbers), or a Cryptomatte rank-0 ID (a
// 32-bit hash stored in a float's bits). Both are compared by their bits and renumbered 1, 2, 3... in the
// order the rows meet them (0 where nothing is covered), so the pass compares small whole numbers that any
// image format holds exactly.
//
// An object is ground when it fills the frame's edges: it covers at least kGroundMinShare of the frame and
// touches at least two of its four edges (the floor: bottom, left and right; a wall: top, left and right),
// or it covers more than kGroundLargeShare; or when it is one plane running out of the frame (the rule of
// planes, below: a ceiling's strip, a wall in pieces round a window). The objects standing in the frame
// are the subject. When that would leave no subject at all (a close-up filling the frame), nothing is
// ground. `groundIds` and `subjectIds`, when given, name objects by their original ID (the IndexOB number,
// or the Cryptomatte hash as 8 hex digits; gbuffer_from_exr.cpp turns names from the manifest into hashes)
// and win over the rules.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace charcoal::exr {

inline constexpr float kGroundMinShare = 0.04f;
inline constexpr float kGroundLargeShare = 0.3f;
// An object that is one plane - kPlanarShare of its pixels facing within kPlanarDegrees of its mean normal
// - runs out of the frame (touches an edge) and covers at least kPlanarMinShare of it is ground too: a
// room's ceiling strip, the pieces of a wall round a window, a skirting board. What a draughtsman draws as
// the subject has a form that turns (a box shows two or three faces), or stands whole in the frame (a
// chair's flat back, a rug).
inline constexpr float kPlanarShare = 0.9f;
inline constexpr float kPlanarDegrees = 8.0f;
inline constexpr float kPlanarMinShare = 0.005f;

struct FigureGround {
    std::vector<float> ids;    // per pixel: the renumbered ID, 0 off the surface
    std::vector<float> ground; // per pixel: 1 ground, 0 subject or off the surface
    uint32_t objects = 0;      // how many IDs the frame has
    uint32_t groundObjects = 0;
    std::vector<std::string> unmatched; // names in the GroundChoice that no object in the frame has
};

struct GroundChoice {
    std::vector<std::string> groundIds, subjectIds; // parseObjectIdName's: "3", "a2c45f2d", "Floor"
};

// `ids` and `covered` per pixel, rows top-down; `covered[i]` false where no surface is.
// `normals`, 4 floats a pixel (x, y, z and one unused: the surface normal), for the rule of planes above;
// without them (or fewer than the pixels need) only the edges' rule holds.
FigureGround figureGround(const std::vector<float>& ids, const std::vector<uint8_t>& covered, uint32_t width,
                          uint32_t height, const GroundChoice& choice = {},
                          std::span<const float> normals = {});

// A user's name for an object made canonical, as idName() names the ID it means: a whole number from 0 to
// 16777215 (an IndexOB or IndexMA pass), 8 hex digits (a Cryptomatte hash: the float with those bits), or
// else the text itself, an object's name for the file's Cryptomatte manifest to resolve. Throws
// charcoal::Error for an empty name.
std::string parseObjectIdName(const std::string& text);
// Whether a canonical name is an object's name rather than a number or a hash.
bool isObjectName(const std::string& canonical);
// idName() of the ID whose bits are `hex`, 8 hex digits (a Cryptomatte manifest's entry).
std::string hashName(const std::string& hex);

// How an ID is named to the user: the whole number it holds ("3"), or its bits as 8 hex digits (a
// Cryptomatte hash, as the file's manifest lists it).
std::string idName(float id);

} // namespace charcoal::exr
