// The scenario reference (docs/scenarios.md), generated from the published JSON Schema so the
// page and the validator cannot disagree. `solobench schema --markdown` prints it, and a test
// fails when the checked-in page differs from what the schema gives.
//
// The page is Markdown: a section per object of the schema, each with a table of its keys
// (JSON pointer, type, unit, allowed values, default, description), in schema order, then a
// section per shared type. A local "#/definitions/NAME" used once is inlined where it is used
// (its keys get that place's pointers, `*` standing for any array index); one used more often,
// or never, is a shared type, linked from each use and described once, with where it is used.
// Types, bounds, enums, patterns, titles, defaults and required keys come from the schema
// as written; the unit comes from the key's name (the schema's convention: SI, a unit suffix
// such as `_m`, `_rad_s`, `_deg`). Only local references are followed.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace solobench::scenario {

// The whole reference page for `schema`, ending in a newline. Deterministic: the same schema
// gives the same bytes. Throws std::invalid_argument on a $ref that is not a local
// "#/..." pointer into `schema`.
std::string SchemaReference(const nlohmann::ordered_json& schema);

// The unit a key's name carries, in words: "m/s" for "vx_m_s", "N·m/rad" for "kp_Nm_per_rad";
// "" when the name has no unit suffix.
std::string UnitOfKey(const std::string& key);

}  // namespace solobench::scenario
