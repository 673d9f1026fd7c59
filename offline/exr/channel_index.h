// offline/exr/channel_index.h — an EXR file's channels by name, as the profiles look them up.
#pragma once

#include "offline/exr/roles.h"
#include "offline/io/exr_channels.h"

#include <map>
#include <string>
#include <vector>

namespace charcoal::exr {

// The channels visible to a mapping: every part's, or one part's under --part.
class ChannelIndex {
public:
    // Throws charcoal::Error listing the file's parts when `part` is not empty and names none of them.
    ChannelIndex(const io::ExrFile& file, const std::string& part);

    const io::ExrFile& file() const { return file_; }
    int partIndex() const { return partIndex_; } // the part --part chose; -1: every part

    // The channel of that name, or null. Throws when the name is in several parts: which one is meant
    // cannot be guessed.
    const io::ExrChannel* find(const std::string& name) const;
    // All of `names`, in order, or nothing.
    std::vector<const io::ExrChannel*> findAll(const std::vector<std::string>& names) const;
    // The components of `layer` for the role: layer.X/Y/Z, layer.R/G/B... for a normal, layer.U/V... for a
    // UV (the suffixes of roleSuffixes), the first set complete in the file; empty when none is.
    std::vector<const io::ExrChannel*> findLayer(const std::string& layer, Role role) const;

    std::vector<std::string> names() const; // in name order

private:
    const io::ExrFile& file_;
    int partIndex_ = -1;
    std::map<std::string, std::vector<const io::ExrChannel*>> byName_;
};

} // namespace charcoal::exr
