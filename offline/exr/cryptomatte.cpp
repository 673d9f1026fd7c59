#include "offline/exr/cryptomatte.h"

#include "charcoal/error.h"
#include "offline/io/json_parse.h"

#include <ImfStringAttribute.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>

namespace charcoal::exr {
namespace {

bool isHash(std::string& text) {
    if (text.size() != 8 || !std::all_of(text.begin(), text.end(), [](char c) {
            return std::isxdigit(static_cast<unsigned char>(c)) != 0;
        }))
        return false;
    for (char& c : text)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return true;
}

} // namespace

std::map<std::string, std::string> cryptomatteManifest(const io::ExrFile& file,
                                                       const io::ExrChannel& channel) {
    // The layer's channels are its name, a two-digit rank pair and a component: "<name>00.r".
    const size_t dot = channel.name.rfind('.');
    if (dot == std::string::npos || dot < 2) return {};
    const std::string layer = channel.name.substr(0, dot - 2);
    const Imf::Header& header = file.header(channel.part);
    const std::string prefix = "cryptomatte/", nameSuffix = "/name";
    for (auto it = header.begin(); it != header.end(); ++it) {
        const std::string key = it.name();
        if (key.rfind(prefix, 0) != 0 || key.size() <= prefix.size() + nameSuffix.size() ||
            key.compare(key.size() - nameSuffix.size(), nameSuffix.size(), nameSuffix) != 0)
            continue;
        const auto* name = dynamic_cast<const Imf::StringAttribute*>(&it.attribute());
        if (!name || name->value() != layer) continue;
        const std::string manifestKey = key.substr(0, key.size() - nameSuffix.size()) + "/manifest";
        const auto* manifest = header.findTypedAttribute<Imf::StringAttribute>(manifestKey);
        if (!manifest) return {};
        // Built by appending: GCC 12's -Wrestrict misfires on "'" + std::string (a known false positive).
        std::string context = "'";
        context += file.path().string();
        context += "', attribute " + manifestKey;
        const auto json = io::parseJson<nlohmann::json>(manifest->value(), context);
        if (!json.is_object())
            throw Error(context + ": expected a JSON object of object names to 8 hex digits");
        std::map<std::string, std::string> names;
        for (auto entry = json.begin(); entry != json.end(); ++entry) {
            std::string hash = entry.value().is_string() ? entry.value().get<std::string>() : std::string();
            if (!isHash(hash))
                throw Error(context + ": object '" + entry.key() + "' has " +
                            entry.value().dump().substr(0, 40) + ", expected its ID's hash as 8 hex digits");
            names.emplace(entry.key(), std::move(hash));
        }
        return names;
    }
    return {};
}

} // namespace charcoal::exr
