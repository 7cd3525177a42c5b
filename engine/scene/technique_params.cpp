#include "engine/scene/technique_params.h"

#include "engine/core/error.h"
#include "engine/io/load_image.h"
#include "engine/scene/model_images.h"
#include "engine/scene/scene_paths.h"
#include "engine/scene/toml_reader.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace texel {

namespace {

// "[1, 2]" or "[[4, 0, 0], [0, 6, 0]]", as the scene writes it.
std::string listText(const NumberList& l) {
    std::string text = "[";
    for (size_t i = 0; i < l.values.size(); ++i) {
        const bool first = i % size_t(l.width) == 0, last = (i + 1) % size_t(l.width) == 0;
        if (i != 0) text += ", ";
        if (l.width > 1 && first) text += "[";
        text += formatNumber(l.values[i]);
        if (l.width > 1 && last) text += "]";
    }
    return text + "]";
}

std::string valueText(const ParamValue& v) {
    if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
    if (const double* d = std::get_if<double>(&v)) return formatNumber(*d);
    if (const NumberList* l = std::get_if<NumberList>(&v)) return listText(*l);
    return "'" + std::get<std::string>(v) + "'";
}

const char* typeName(const ParamValue& v) {
    return std::holds_alternative<bool>(v)         ? "boolean"
           : std::holds_alternative<double>(v)     ? "number"
           : std::holds_alternative<NumberList>(v) ? "array"
                                                   : "string";
}

std::string listProblem(const ParamDecl& d, const NumberList& l) {
    const std::string item =
        d.width == 1 ? "numbers" : "arrays of " + std::to_string(d.width) + " numbers";
    if (l.width != d.width || l.values.empty() || l.items() > size_t(d.maxItems))
        return "must be an array of 1 to " + std::to_string(d.maxItems) + " " + item;
    for (double x : l.values) {
        if (!std::isfinite(x)) return "must hold finite numbers";
        if (x < d.min || x > d.max)
            return "must hold numbers between " + formatNumber(d.min) + " and " +
                   formatNumber(d.max);
    }
    return {};
}

const ParamDecl* findDecl(const std::vector<ParamDecl>& decls, const std::string& name) {
    for (const ParamDecl& d : decls)
        if (d.name == name) return &d;
    return nullptr;
}

// What is wrong with `v` for `d`, or empty.
std::string problem(const ParamDecl& d, const ParamValue& v) {
    switch (d.type) {
    case ParamType::Bool:
        if (!std::holds_alternative<bool>(v)) return "must be a boolean";
        return {};
    case ParamType::NumberList: {
        const NumberList* l = std::get_if<NumberList>(&v);
        if (!l) return "must be an array";
        return listProblem(d, *l);
    }
    case ParamType::Int:
    case ParamType::Float: {
        const double* x = std::get_if<double>(&v);
        if (!x) return std::string("must be a number");
        if (!std::isfinite(*x)) return "must be finite";
        if (d.type == ParamType::Int && *x != std::floor(*x)) return "must be an integer";
        if (*x < d.min || *x > d.max)
            return "must be between " + formatNumber(d.min) + " and " + formatNumber(d.max);
        return {};
    }
    case ParamType::Choice: {
        const std::string* s = std::get_if<std::string>(&v);
        if (!s || std::find(d.choices.begin(), d.choices.end(), *s) == d.choices.end())
            return "must be one of " + joinNames(d.choices);
        return {};
    }
    case ParamType::Image:
        if (!std::holds_alternative<std::string>(v)) return "must be a string";
        return {};
    }
    return {};
}

bool isChoice(const ParamDecl& d, const std::string& s) {
    return std::find(d.choices.begin(), d.choices.end(), s) != d.choices.end();
}

} // namespace

std::string imageFileProblem(const std::filesystem::path& path) {
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(status)) return "no such file";
    if (!std::filesystem::is_regular_file(status)) return "not a regular file";
    if (!isSupportedImageExtension(path))
        return "not an image file (.png, .jpg, .jpeg, .bmp, .tif, .tiff, .exr, .hdr)";
    return {};
}

namespace {

std::string imageAlternatives(const ParamDecl& d) {
    return d.choices.empty() ? "an image file"
                             : "one of " + joinNames(d.choices) + " or an image file";
}

} // namespace

ParamDecl numberParam(std::string name, double min, double max, double value, std::string doc) {
    ParamDecl d;
    d.name = std::move(name);
    d.type = ParamType::Float;
    d.min = min;
    d.max = max;
    d.defaultValue = value;
    d.doc = std::move(doc);
    return d;
}

ParamDecl integerParam(std::string name, int min, int max, int value, std::string doc) {
    ParamDecl d = numberParam(std::move(name), min, max, value, std::move(doc));
    d.type = ParamType::Int;
    return d;
}

ParamDecl boolParam(std::string name, bool value, std::string doc) {
    ParamDecl d;
    d.name = std::move(name);
    d.type = ParamType::Bool;
    d.change = ParamChange::Pipeline;
    d.defaultValue = value;
    d.doc = std::move(doc);
    return d;
}

ParamDecl choiceParam(std::string name, std::vector<std::string> choices, std::string doc) {
    ParamDecl d;
    d.name = std::move(name);
    d.type = ParamType::Choice;
    d.change = ParamChange::Pipeline;
    d.defaultValue = choices.at(0);
    d.choices = std::move(choices);
    d.doc = std::move(doc);
    return d;
}

ParamDecl imageParam(std::string name, MapKind kind, std::vector<std::string> builtins,
                     std::string doc) {
    ParamDecl d = choiceParam(std::move(name), std::move(builtins), std::move(doc));
    d.type = ParamType::Image;
    d.change = ParamChange::Image;
    d.mapKind = kind;
    return d;
}

ParamDecl numberListParam(std::string name, int width, int maxItems, double min, double max,
                          NumberList value, std::string doc) {
    ParamDecl d = numberParam(std::move(name), min, max, 0, std::move(doc));
    d.type = ParamType::NumberList;
    d.width = width;
    d.maxItems = maxItems;
    value.width = width;
    d.defaultValue = std::move(value);
    return d;
}

ParamDecl specialized(ParamDecl decl) {
    decl.change = ParamChange::Pipeline;
    return decl;
}

namespace {

// "displacement_path is tessellation", "normal_map is an image file", "relief_accel is a or b".
std::string conditionText(const ParamCondition& c) {
    if (c.imageFile) return c.param + " is an image file";
    std::string text = c.param + " is ";
    for (size_t i = 0; i < c.values.size(); ++i)
        text += (i == 0 ? "" : i + 1 == c.values.size() ? " or " : ", ") + c.values[i];
    return text;
}

std::string conditionsText(const ParamDecl& d) {
    std::string text;
    for (size_t i = 0; i < d.readOnlyWhen.size(); ++i)
        text += (i == 0 ? "" : " and ") + conditionText(d.readOnlyWhen[i]);
    return text;
}

std::string describeType(const ParamDecl& d);

} // namespace

std::string describeParam(const ParamDecl& d) {
    if (d.readOnlyWhen.empty()) return describeType(d);
    return describeType(d) + "; read only when " + conditionsText(d);
}

namespace {

std::string describeType(const ParamDecl& d) {
    switch (d.type) {
    case ParamType::Bool:
        return "boolean, default " + valueText(d.defaultValue);
    case ParamType::Int:
    case ParamType::Float:
        return std::string(d.type == ParamType::Int ? "integer" : "number") + " in [" +
               formatNumber(d.min) + ", " + formatNumber(d.max) + "], default " +
               valueText(d.defaultValue);
    case ParamType::Choice:
        return "one of " + joinNames(d.choices) + "; default " + valueText(d.defaultValue);
    case ParamType::Image:
        return imageAlternatives(d) + "; default " + valueText(d.defaultValue);
    case ParamType::NumberList:
        return "array of 1 to " + std::to_string(d.maxItems) +
               (d.width == 1 ? " numbers" : " " + std::to_string(d.width) + "-vectors") + " in [" +
               formatNumber(d.min) + ", " + formatNumber(d.max) + "], default " +
               valueText(d.defaultValue);
    }
    return {};
}

} // namespace

void TechniqueParams::setRaw(const std::string& name, ParamValue value, std::string where) {
    values_[name] = std::move(value);
    given_[name] = where;
    where_[name] = std::move(where);
}

void TechniqueParams::check(const std::vector<ParamDecl>& decls, const std::string& technique,
                            const std::string& prefix, const std::filesystem::path& baseDir) {
    images_.clear();
    for (auto& [name, value] : values_) {
        const std::string where = where_.count(name) ? where_.at(name) + ": " : "";
        const std::string key = "'" + prefix + "." + name + "'";
        const ParamDecl* d = findDecl(decls, name);
        if (!d) {
            std::vector<std::string> names;
            for (const ParamDecl& p : decls)
                names.push_back(p.name);
            throw InputError(where + key + " is not a parameter of technique '" + technique +
                             "' (" +
                             (names.empty() ? "it takes none" : "it takes " + joinNames(names)) +
                             "; or a misspelt material key)");
        }
        const std::string bad = problem(*d, value);
        if (!bad.empty())
            throw InputError(where + key + " " + bad + ", got " + typeName(value) + " " +
                             valueText(value));
        if (d->type == ParamType::Image && !isChoice(*d, std::get<std::string>(value))) {
            const std::string& text = std::get<std::string>(value);
            if (text.empty())
                throw InputError(where + key + " must be " + imageAlternatives(*d) + ", got ''");
            // An image inside a loaded model (a glTF's normal texture): GpuScene reads it there.
            if (isModelImageName(text)) {
                images_.push_back({name, text, d->mapKind});
                continue;
            }
            std::filesystem::path path;
            try {
                path = resolveScenePath(baseDir, text);
            } catch (const InputError& e) {
                throw InputError(where + key + " " + e.what());
            }
            const std::string bad = imageFileProblem(path);
            if (!bad.empty())
                throw InputError(where + key + " must be " + imageAlternatives(*d) + ": '" +
                                 path.string() + "': " + bad);
            value = path.string();
            images_.push_back({name, path, d->mapKind});
        }
    }
    std::map<std::string, std::string> given; // the keys the scene set, with "where: "
    for (const auto& [name, where] : given_)
        given[name] = where.empty() ? "" : where + ": ";
    for (const ParamDecl& d : decls)
        if (!values_.count(d.name)) values_[d.name] = d.defaultValue;
    where_.clear();
    // A mode-dependent key the scene set is read in this mode, or it would do nothing.
    for (const auto& [name, where] : given) {
        const ParamDecl& d = *findDecl(decls, name);
        for (const ParamCondition& c : d.readOnlyWhen) {
            const ParamDecl* mode = findDecl(decls, c.param);
            if (!mode)
                throw Error("technique '" + technique + "': '" + name + "' is read only when '" +
                            c.param + "', which it does not declare");
            const ParamValue& value = values_.at(c.param);
            const bool holds = c.imageFile ? isImage(c.param)
                                           : std::find(c.values.begin(), c.values.end(),
                                                       std::holds_alternative<std::string>(value)
                                                           ? std::get<std::string>(value)
                                                           : valueText(value)) != c.values.end();
            // A --set that switches the mode leaves the file's keys of the old mode unread: not
            // the user's mistake, as the file cannot be changed from the command line.
            const auto overridden = [&](const std::string& n) {
                return given.count(n) && given.at(n).rfind("--set ", 0) == 0;
            };
            if (!holds && overridden(c.param) && !overridden(name)) continue;
            if (!holds)
                throw InputError(
                    where + "'" + prefix + "." + name + "' does nothing here: " + "technique '" +
                    technique + "' reads it only when " + conditionsText(d) + ", and " + c.param +
                    " is " + valueText(value) + (given.count(c.param) ? "" : " (its default)"));
        }
    }
}

const ParamValue& TechniqueParams::at(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end())
        throw Error("technique parameter '" + name + "' was not declared (or not checked)");
    return it->second;
}

double TechniqueParams::number(const std::string& name) const {
    return std::get<double>(at(name));
}

bool TechniqueParams::flag(const std::string& name) const {
    return std::get<bool>(at(name));
}

const NumberList& TechniqueParams::numbers(const std::string& name) const {
    return std::get<NumberList>(at(name));
}

const std::string& TechniqueParams::choice(const std::string& name) const {
    return std::get<std::string>(at(name));
}

int TechniqueParams::choiceIndex(const std::string& name,
                                 const std::vector<std::string>& choices) const {
    const std::string& value = choice(name);
    for (size_t i = 0; i < choices.size(); ++i)
        if (choices[i] == value) return int(i);
    throw Error("'" + name + "' = '" + value + "' is not among the choices its technique knows");
}

bool TechniqueParams::isImage(const std::string& name) const {
    at(name); // declared
    for (const ParamImage& image : images_)
        if (image.param == name) return true;
    return false;
}

} // namespace texel
