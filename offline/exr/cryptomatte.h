// offline/exr/cryptomatte.h — the names behind a Cryptomatte ID pass (Cryptomatte 1.2.0 specification:
// "cryptomatte/<key>/name" names the layer, "cryptomatte/<key>/manifest" maps each object's name to its
// ID's hash as 8 hex digits), so a user can name the objects of an EXR file as they are named in the scene:
// --ground-ids Floor,Wall.
#pragma once

#include "offline/io/exr_channels.h"

#include <map>
#include <string>

namespace charcoal::exr {

// The manifest of the Cryptomatte layer `channel` belongs to ("ViewLayer.CryptoObject00.r" belongs to the
// layer named "ViewLayer.CryptoObject"): object name -> 8 lower-case hex digits. Empty when the channel is
// no Cryptomatte layer's or its header carries no manifest (a sidecar manifest file is not read). Throws
// charcoal::Error naming the file and the attribute when the manifest is not a JSON object of names to
// 8 hex digits.
std::map<std::string, std::string> cryptomatteManifest(const io::ExrFile& file,
                                                       const io::ExrChannel& channel);

} // namespace charcoal::exr
