#include "tyrelab/Parameters.hpp"

#include "tyrelab/Errors.hpp"
#include "tyrelab/Format.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tyrelab {

ParamSpec ParamSpec::of(std::string name, ParamType types, std::string doc)
{
    ParamSpec spec;
    spec.name = std::move(name);
    spec.types = types;
    spec.doc = std::move(doc);
    return spec;
}

ParamSpec& ParamSpec::required()
{
    isRequired = true;
    return *this;
}
ParamSpec& ParamSpec::withDefault(json value)
{
    defaultValue = std::move(value);
    return *this;
}
ParamSpec& ParamSpec::inUnit(std::string u)
{
    unit = std::move(u);
    return *this;
}
ParamSpec& ParamSpec::min(double v, bool exclusive)
{
    lower = v;
    lowerExclusive = exclusive;
    return *this;
}
ParamSpec& ParamSpec::max(double v, bool exclusive)
{
    upper = v;
    upperExclusive = exclusive;
    return *this;
}
ParamSpec& ParamSpec::oneOf(std::vector<std::string> values)
{
    choices = std::move(values);
    return *this;
}
ParamSpec& ParamSpec::withFields(ParamSet set)
{
    fields = std::make_shared<const ParamSet>(std::move(set));
    return *this;
}
ParamSpec& ParamSpec::eachItem(ParamSpec item)
{
    items = std::make_shared<const ParamSpec>(std::move(item));
    return *this;
}

namespace {

std::string typeWords(ParamType t)
{
    std::vector<std::string> words;
    if (accepts(t, ParamType::Number)) words.emplace_back("a number");
    else if (accepts(t, ParamType::Integer)) words.emplace_back("an integer");
    if (accepts(t, ParamType::String)) words.emplace_back("a string");
    if (accepts(t, ParamType::Boolean)) words.emplace_back("true/false");
    if (accepts(t, ParamType::Object)) words.emplace_back("an object");
    if (accepts(t, ParamType::Array)) words.emplace_back("an array");
    std::string s;
    for (std::size_t i = 0; i < words.size(); ++i) s += (i ? " or " : "") + words[i];
    return s;
}

bool typeMatches(ParamType t, const json& v)
{
    if (v.is_number_integer() && (accepts(t, ParamType::Integer) || accepts(t, ParamType::Number))) return true;
    if (v.is_number_float()) return accepts(t, ParamType::Number);
    if (v.is_string()) return accepts(t, ParamType::String);
    if (v.is_boolean()) return accepts(t, ParamType::Boolean);
    if (v.is_object()) return accepts(t, ParamType::Object);
    if (v.is_array()) return accepts(t, ParamType::Array);
    return false;
}

// Edit distance with adjacent transpositions (optimal string alignment), case-insensitive:
// the usual typos are a wrong, missing, extra or swapped letter ("xmni" is one edit from "xmin").
std::size_t editDistance(const std::string& a, const std::string& b)
{
    const auto eq = [](char x, char y) { return std::tolower(x) == std::tolower(y); };
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
        for (std::size_t j = 1; j <= b.size(); ++j) {
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (eq(a[i - 1], b[j - 1]) ? 0 : 1)});
            if (i > 1 && j > 1 && eq(a[i - 1], b[j - 2]) && eq(a[i - 2], b[j - 1]))
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[a.size()][b.size()];
}

}  // namespace

std::string ParamSpec::expectation() const
{
    std::string s = typeWords(types);
    if (!unit.empty()) s += " in " + unit;
    if (lower) s += std::string(lowerExclusive ? " > " : " >= ") + formatNumber(*lower);
    if (upper) s += std::string(upperExclusive ? " < " : " <= ") + formatNumber(*upper);
    if (!choices.empty()) {
        s = "one of";
        for (std::size_t i = 0; i < choices.size(); ++i) s += (i ? ", '" : " '") + choices[i] + "'";
    }
    return s;
}

ParamSpec& ParamSet::add(std::string name, ParamType types, std::string doc)
{
    specs_.push_back(ParamSpec::of(std::move(name), types, std::move(doc)));
    return specs_.back();
}

ParamSpec& ParamSet::object(std::string name, std::string doc, ParamSet fields)
{
    return add(std::move(name), ParamType::Object, std::move(doc)).withFields(std::move(fields));
}

const ParamSpec* ParamSet::find(const std::string& name) const
{
    auto it = std::find_if(specs_.begin(), specs_.end(), [&](const ParamSpec& s) { return s.name == name; });
    return it == specs_.end() ? nullptr : &*it;
}

std::vector<std::string> closestNames(const std::string& word, const std::vector<std::string>& candidates)
{
    std::vector<std::pair<std::size_t, std::string>> scored;
    const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
    for (const auto& c : candidates) {
        const std::size_t d = editDistance(word, c);
        if (d <= limit) scored.emplace_back(d, c);
    }
    std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<std::string> out;
    for (std::size_t i = 0; i < scored.size() && i < 3; ++i) out.push_back(scored[i].second);
    return out;
}

json validateValue(const ParamSpec& spec, const ConfigNode& node)
{
    const json& v = node.value();
    if (!typeMatches(spec.types, v)) throw node.error(spec.expectation());
    if (v.is_number()) {
        const double x = v.get<double>();
        const bool ok = std::isfinite(x) && !(spec.lower && (spec.lowerExclusive ? x <= *spec.lower : x < *spec.lower)) &&
                        !(spec.upper && (spec.upperExclusive ? x >= *spec.upper : x > *spec.upper));
        if (!ok) throw node.error(spec.expectation());
    }
    if (v.is_string() && !spec.choices.empty() &&
        std::find(spec.choices.begin(), spec.choices.end(), v.get<std::string>()) == spec.choices.end()) {
        std::string msg = spec.expectation();
        const auto near = closestNames(v.get<std::string>(), spec.choices);
        if (!near.empty()) msg += " (did you mean '" + near.front() + "'?)";
        throw node.error(msg);
    }
    if (v.is_object() && spec.fields) return spec.fields->validate(node);
    if (v.is_array() && spec.items) {
        json out = json::array();
        for (std::size_t i = 0; i < v.size(); ++i) out.push_back(validateValue(*spec.items, node[i]));
        return out;
    }
    return v;
}

json ParamSet::validate(const ConfigNode& node) const
{
    const json& v = node.value();
    if (!v.is_object()) throw node.error("an object");
    std::vector<std::string> known;
    for (const auto& s : specs_) known.push_back(s.name);
    for (const auto& [key, _] : v.items()) {
        if (find(key)) continue;
        std::string msg = "unknown key '" + key + "'";
        const auto near = closestNames(key, known);
        if (!near.empty()) msg += " (did you mean '" + near.front() + "'?)";
        else {
            msg += "; allowed keys:";
            for (std::size_t i = 0; i < known.size(); ++i) msg += (i ? ", " : " ") + known[i];
        }
        throw node.fail(msg);
    }
    json out = json::object();
    for (const auto& s : specs_) {
        if (node.has(s.name)) {
            out[s.name] = validateValue(s, node[s.name]);
        } else if (s.isRequired) {
            throw node.fail("missing required key '" + s.name + "' (" + s.expectation() + ": " + s.doc + ")");
        } else if (s.defaultValue && s.fields && s.defaultValue->is_object()) {
            // An absent object is its default object with its own fields' defaults filled in,
            // as if the user had written it.
            out[s.name] = s.fields->validate(ConfigNode(std::make_shared<const json>(*s.defaultValue),
                                                        node.source() + ": the default of " + node.path() + "/" + s.name));
        } else if (s.defaultValue) {
            out[s.name] = *s.defaultValue;
        }
    }
    return out;
}

namespace {

json specSchema(const ParamSpec& s)
{
    json j = json::object();
    json types = json::array();
    if (accepts(s.types, ParamType::Number)) types.push_back("number");
    else if (accepts(s.types, ParamType::Integer)) types.push_back("integer");
    if (accepts(s.types, ParamType::String)) types.push_back("string");
    if (accepts(s.types, ParamType::Boolean)) types.push_back("boolean");
    if (accepts(s.types, ParamType::Object)) types.push_back("object");
    if (accepts(s.types, ParamType::Array)) types.push_back("array");
    j["type"] = types.size() == 1 ? types[0] : types;
    std::string description = s.doc;
    if (!s.unit.empty()) description += " [" + s.unit + "]";
    j["description"] = description;
    if (s.lower) j[s.lowerExclusive ? "exclusiveMinimum" : "minimum"] = *s.lower;
    if (s.upper) j[s.upperExclusive ? "exclusiveMaximum" : "maximum"] = *s.upper;
    if (!s.choices.empty()) j["enum"] = s.choices;
    if (s.defaultValue) j["default"] = *s.defaultValue;
    if (s.fields) {
        const json sub = s.fields->schema();
        for (const auto& [k, val] : sub.items())
            if (k != "type") j[k] = val;
    }
    if (s.items) j["items"] = specSchema(*s.items);
    return j;
}

}  // namespace

json ParamSet::schema() const
{
    json props = json::object();
    json required = json::array();
    for (const auto& s : specs_) {
        props[s.name] = specSchema(s);
        if (s.isRequired) required.push_back(s.name);
    }
    json j = {{"type", "object"}, {"properties", props}, {"additionalProperties", false}};
    if (!required.empty()) j["required"] = required;
    return j;
}

}  // namespace tyrelab
