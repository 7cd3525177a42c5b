#pragma once
// One ImGui widget per declared technique parameter (ParamDecl), so the panel follows the
// declarations: a technique added later gets its panel entries by declaring its parameters.
//   Float/Int with a finite range: a slider over [min, max]; unbounded: a drag field.
//   Bool: a checkbox.  Choice: a combo of its choices.  Image: a combo of the built-in
//   alternatives (a file value is shown, not edited).
// A parameter the current mode does not read (ParamDecl::readOnlyWhen) is drawn disabled: setting
// it would be refused as doing nothing.
#include "engine/scene/technique_params.h"

#include <string>
#include <vector>

namespace texel {

// Draws `decl`'s widget for the value in `params`; when the user changed it, returns the new
// value in --set's syntax (a TOML value: 0.25, true, "name"), else empty (each step of a drag
// is a change: a specialized() number then creates a pipeline per step). `layoutKey`, when not empty, prints the widget's rectangle
// (window pixels) as "texel-view: widget KEY X Y W H" (--print-widgets, for scripted clicks).
std::string paramWidget(const ParamDecl& decl, const std::vector<ParamDecl>& decls,
                        const TechniqueParams& params, const std::string& layoutKey);

// Whether the mode parameters `decl` depends on hold in `params` (readOnlyWhen; true if none).
bool paramIsRead(const ParamDecl& decl, const std::vector<ParamDecl>& decls,
                 const TechniqueParams& params);

// A double in --set's syntax, exact enough to round-trip a float ("%.9g").
std::string numberText(double value);

} // namespace texel
