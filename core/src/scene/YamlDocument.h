#pragma once
// One YAML document loaded safely from a scene file's text: deep `[`/`{` nesting refused before yaml-cpp
// recurses into it, more than one document refused (without yaml-cpp 0.7's LoadAll loop), and yaml-cpp's
// exceptions turned into located Errors. Also YAML marks as the 1-based positions messages cite.

#include <string>

#include <yaml-cpp/yaml.h>

namespace pathlab::core::detail
{

/// 1-based line of @p m, 0 when unknown.
int lineOf(const YAML::Mark &m);
/// 1-based column of @p m, 0 when unknown.
int columnOf(const YAML::Mark &m);

/// Parses @p text as exactly one YAML document (an empty text gives a null node).
/// @throws Error naming @p source and the place: nesting deeper than kMaxSceneNesting, more than one
/// document, or invalid YAML.
YAML::Node loadYamlDocument(const std::string &text, const std::string &source);

}  // namespace pathlab::core::detail
