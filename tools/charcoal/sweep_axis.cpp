#include "tools/charcoal/sweep_axis.h"

#include "tools/charcoal/cli_common.h"
#include "tools/charcoal/param_options.h"
#include "tools/charcoal/suggest.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace charcoal::tools {

namespace {

constexpr int kDefaultSteps = 5;

std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    size_t start = 0;
    while (true) {
        size_t at = text.find(separator, start);
        parts.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
        if (at == std::string::npos) return parts;
        start = at + 1;
    }
}

class AxisParser {
public:
    explicit AxisParser(std::string text) : text_(std::move(text)) {}

    [[noreturn]] void fail(const std::string& why) const {
        throw UsageError("--vary '" + text_ + "': " + why);
    }

    SweepAxis parse() {
        size_t equals = text_.find('=');
        if (equals == std::string::npos || equals == 0 || equals + 1 == text_.size())
            fail("expected NAME=VALUES, e.g. ratio=0..1:5 or grain=coherent,classic");
        axis_.name = text_.substr(0, equals);
        values_ = text_.substr(equals + 1);
        std::string name = axis_.name;
        int component = -1;
        if (size_t dot = name.find('.'); dot != std::string::npos && dot + 2 == name.size()) {
            const char* axes = "xyz";
            const char* found = std::strchr(axes, name[dot + 1]);
            if (!found || !*found) fail("'" + name + "': a component is .x, .y or .z");
            component = int(found - axes);
            name = name.substr(0, dot);
        }
        if (parseField(name, component) || parseChoice(name, component) || parseSeed(name, component)) {
            if (axis_.values.size() < 2 || axis_.values.size() > kMaxSweepValues)
                fail("gives " + std::to_string(axis_.values.size()) + " value(s); a sweep takes 2 to " +
                     std::to_string(kMaxSweepValues));
            return axis_;
        }
        fail("'" + name + "' is not a parameter" + didYouMean(name, paramNames()));
    }

private:
    std::string text_, values_;
    SweepAxis axis_;

    float number(const std::string& item) const {
        std::optional<float> value = parseFloat(item);
        if (!value) fail("'" + item + "' is not a number");
        return *value;
    }

    // "A..B:N" or "A..B" -> N evenly spaced numbers; else a comma-separated list.
    std::vector<float> numbers(const std::string& text) const {
        size_t dots = text.find("..");
        if (dots == std::string::npos) {
            std::vector<float> list;
            for (const std::string& item : split(text, ','))
                list.push_back(number(item));
            return list;
        }
        std::string rest = text.substr(dots + 2);
        int steps = kDefaultSteps;
        if (size_t colon = rest.find(':'); colon != std::string::npos) {
            float count = number(rest.substr(colon + 1));
            if (count != std::floor(count) || count < 2 || count > float(kMaxSweepValues))
                fail("':" + rest.substr(colon + 1) + "': the count is a whole number from 2 to " +
                     std::to_string(kMaxSweepValues));
            steps = int(count);
            rest = rest.substr(0, colon);
        }
        float from = number(text.substr(0, dots)), to = number(rest);
        std::vector<float> list;
        for (int i = 0; i < steps; ++i) {
            // Rounded to 4 decimals: labels and command lines then read 0.25, not 0.2500001.
            float t = from + (to - from) * float(i) / float(steps - 1);
            list.push_back(std::round(t * 1e4f) / 1e4f);
        }
        return list;
    }

    void checkRange(const ParamField& field, float value) const {
        if (value < field.min || value > field.max)
            fail(shortestDecimal(value) + " is out of " + field.name + "'s range [" +
                 shortestDecimal(field.min) + ", " + shortestDecimal(field.max) + "]");
    }

    bool parseField(const std::string& name, int component) {
        for (const ParamField& field : paramFields()) {
            if (name != field.name) continue;
            axis_.movesLight = name == "light";
            if (component >= field.components)
                fail("'" + name + "' has one component: no ." + std::string(1, "xyz"[component]));
            if (field.components == 1 || component >= 0) {
                const int c = std::max(component, 0);
                for (float v : numbers(values_)) {
                    checkRange(field, v);
                    axis_.labels.push_back(shortestDecimal(v));
                    axis_.values.push_back([&field, c, v](Params& p) { field.get(p)[c] = v; });
                }
                return true;
            }
            for (const std::string& vector : split(values_, ';')) {
                std::vector<float> v = numbers(vector);
                if (int(v.size()) != field.components)
                    fail("'" + vector + "': " + name + " takes " + std::to_string(field.components) +
                         " numbers X,Y,Z per value, values separated by ';' (or vary one: " + name +
                         ".x=...)");
                std::string label;
                for (float x : v) {
                    checkRange(field, x);
                    label += (label.empty() ? "" : ",") + shortestDecimal(x);
                }
                axis_.labels.push_back(label);
                axis_.values.push_back(
                    [&field, v](Params& p) { std::copy(v.begin(), v.end(), field.get(p)); });
            }
            return true;
        }
        return false;
    }

    bool parseChoice(const std::string& name, int component) {
        for (const ParamChoice& choice : paramChoices()) {
            if (name != choice.name) continue;
            if (component >= 0) fail("'" + name + "' has no components");
            std::vector<std::string> wanted =
                values_ == "all" ? std::vector<std::string>() : split(values_, ',');
            if (wanted.empty())
                for (const char* value : choice.values)
                    wanted.emplace_back(value);
            for (const std::string& item : wanted) {
                uint32_t index = 0;
                while (index < choice.values.size() && item != choice.values[index])
                    ++index;
                if (index == choice.values.size()) {
                    std::vector<std::string> names(choice.values.begin(), choice.values.end());
                    fail("'" + item + "' is not a " + name + didYouMean(item, names));
                }
                axis_.labels.push_back(item);
                axis_.values.push_back([&choice, index](Params& p) { choice.set(p, index); });
            }
            return true;
        }
        return false;
    }

    bool parseSeed(const std::string& name, int component) {
        if (name != "seed") return false;
        if (component >= 0) fail("'seed' has no components");
        std::vector<long long> seeds;
        auto whole = [&](const std::string& item) {
            if (item.empty() || item.size() > 10 ||
                item.find_first_not_of("0123456789") != std::string::npos || std::stoll(item) > UINT32_MAX)
                fail("'" + item + "' is not a seed (a whole number from 0 to " + std::to_string(UINT32_MAX) +
                     ")");
            return std::stoll(item);
        };
        if (size_t dots = values_.find(".."); dots != std::string::npos) {
            long long from = whole(values_.substr(0, dots)), to = whole(values_.substr(dots + 2));
            if (to < from || to - from + 1 > static_cast<long long>(kMaxSweepValues))
                fail("a seed range runs upwards over 2 to " + std::to_string(kMaxSweepValues) + " seeds");
            for (long long s = from; s <= to; ++s)
                seeds.push_back(s);
        } else {
            for (const std::string& item : split(values_, ','))
                seeds.push_back(whole(item));
        }
        for (long long s : seeds) {
            axis_.labels.push_back(std::to_string(s));
            axis_.values.push_back([s](Params& p) { p.seed = uint32_t(s); });
        }
        return true;
    }
};

} // namespace

SweepAxis parseSweepAxis(const std::string& text) {
    return AxisParser(text).parse();
}

} // namespace charcoal::tools
