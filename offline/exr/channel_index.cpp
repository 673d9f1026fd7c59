#include "offline/exr/channel_index.h"

#include "charcoal/error.h"

namespace charcoal::exr {

ChannelIndex::ChannelIndex(const io::ExrFile& file, const std::string& part) : file_(file) {
    if (!part.empty()) {
        std::vector<std::string> names;
        for (int p = 0; p < file.partCount(); ++p) {
            names.push_back(quotedName(file.partName(p)));
            if (file.partName(p) == part) partIndex_ = p;
        }
        if (partIndex_ < 0)
            throw Error("input " + quotedName(file.path().string()) + " has no part named '" + part +
                        "'; its parts are " + joined(names));
    }
    for (const io::ExrChannel& channel : file.channels())
        if (partIndex_ < 0 || channel.part == partIndex_) byName_[channel.name].push_back(&channel);
}

const io::ExrChannel* ChannelIndex::find(const std::string& name) const {
    auto it = byName_.find(name);
    if (it == byName_.end()) return nullptr;
    if (it->second.size() > 1) {
        std::vector<std::string> parts;
        for (const io::ExrChannel* c : it->second)
            parts.push_back(quotedName(file_.partName(c->part)));
        throw Error("input " + quotedName(file_.path().string()) + ": channel '" + name + "' is in parts " +
                    joined(parts) + "; choose one with --part NAME");
    }
    return it->second.front();
}

std::vector<const io::ExrChannel*> ChannelIndex::findAll(const std::vector<std::string>& names) const {
    std::vector<const io::ExrChannel*> found;
    for (const std::string& name : names)
        if (const io::ExrChannel* channel = find(name))
            found.push_back(channel);
        else
            return {};
    return found;
}

std::vector<const io::ExrChannel*> ChannelIndex::findLayer(const std::string& layer, Role role) const {
    for (const std::vector<std::string>& suffixes : roleSuffixes(role)) {
        if (int(suffixes.size()) != roleComponents(role)) continue;
        std::vector<std::string> names;
        for (const std::string& suffix : suffixes)
            names.push_back(layer + "." + suffix);
        if (auto found = findAll(names); !found.empty()) return found;
    }
    return {};
}

std::vector<std::string> ChannelIndex::names() const {
    std::vector<std::string> out;
    for (const auto& [name, channels] : byName_)
        out.push_back(name);
    return out;
}

} // namespace charcoal::exr
