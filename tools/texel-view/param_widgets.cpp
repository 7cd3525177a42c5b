#include "tools/texel-view/param_widgets.h"

#include "tools/texel-view/viewer_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace texel {
namespace {

// The declarations' "no bound" is +-1e30; a slider needs a finite span.
bool bounded(const ParamDecl& d) {
    return std::abs(d.min) < 1e29 && std::abs(d.max) < 1e29;
}

std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

// As the scene writes a mode value: a choice's name, a number such as "0".
std::string modeText(const ParamValue& v) {
    if (const auto* s = std::get_if<std::string>(&v)) return *s;
    if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
    if (std::holds_alternative<NumberList>(v)) return {}; // never a mode
    return numberText(std::get<double>(v));
}

std::string comboWidget(const char* label, const std::vector<std::string>& items,
                        const std::string& current) {
    std::string picked;
    if (ImGui::BeginCombo(label, current.c_str())) {
        for (const std::string& item : items) {
            const bool selected = item == current;
            if (ImGui::Selectable(item.c_str(), selected) && !selected) picked = item;
            if (selected) ImGui::SetItemDefaultFocus();
        }
        ImGui::EndCombo();
    }
    return picked;
}

} // namespace

std::string numberText(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", value);
    return text;
}

bool paramIsRead(const ParamDecl& decl, const std::vector<ParamDecl>& decls,
                 const TechniqueParams& params) {
    for (const ParamCondition& c : decl.readOnlyWhen) {
        const auto it = params.values().find(c.param);
        if (it == params.values().end()) return false;
        if (c.imageFile) {
            if (!params.isImage(c.param)) return false;
        } else if (std::find(c.values.begin(), c.values.end(), modeText(it->second)) ==
                   c.values.end()) {
            return false;
        }
    }
    (void)decls;
    return true;
}

std::string paramWidget(const ParamDecl& decl, const std::vector<ParamDecl>& decls,
                        const TechniqueParams& params, const std::string& layoutKey) {
    const auto it = params.values().find(decl.name);
    if (it == params.values().end()) return {};
    const ParamValue& value = it->second;
    const char* label = decl.name.c_str();
    const bool read = paramIsRead(decl, decls, params);
    ImGui::BeginDisabled(!read);
    std::string changed;
    switch (decl.type) {
    case ParamType::Bool: {
        bool v = std::get<bool>(value);
        if (ImGui::Checkbox(label, &v)) changed = v ? "true" : "false";
        break;
    }
    case ParamType::Int: {
        int v = int(std::get<double>(value));
        const bool edited = bounded(decl) ? ImGui::SliderInt(label, &v, int(decl.min), int(decl.max))
                                          : ImGui::DragInt(label, &v);
        if (edited) changed = std::to_string(v);
        break;
    }
    case ParamType::Float: {
        double v = std::get<double>(value);
        const bool edited =
            bounded(decl) ? ImGui::SliderScalar(label, ImGuiDataType_Double, &v, &decl.min,
                                                &decl.max, "%.4g")
                          : ImGui::DragScalar(label, ImGuiDataType_Double, &v, 0.01f, nullptr,
                                              nullptr, "%.4g");
        if (edited) changed = numberText(v);
        break;
    }
    case ParamType::NumberList: {
        // Shown, not edited here: a list is changed by --set or the scene file.
        std::string text;
        for (double x : std::get<NumberList>(value).values)
            text += (text.empty() ? "" : " ") + numberText(x);
        ImGui::LabelText(label, "%s", text.c_str());
        break;
    }
    case ParamType::Choice:
    case ParamType::Image: {
        const std::string& current = std::get<std::string>(value);
        const bool file = decl.type == ParamType::Image && params.isImage(decl.name);
        const std::string shown = file ? "file: " + current.substr(current.rfind('/') + 1) : current;
        const std::string picked = comboWidget(label, decl.choices, shown);
        if (!picked.empty()) changed = quoted(picked);
        break;
    }
    }
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("%s\n%s", decl.doc.c_str(), describeParam(decl).c_str());
    printRect(layoutKey);
    return changed;
}

} // namespace texel
