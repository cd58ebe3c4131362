// `solobench schema [--markdown]`: the scenario JSON Schema as published, or the reference
// page generated from it (docs/scenarios.md is that page:
// `solobench schema --markdown > docs/scenarios.md`).
#include <fstream>
#include <iostream>

#include "harness/cli/cli.h"
#include "harness/scenario/schema_check.h"
#include "harness/scenario/schema_doc.h"

namespace solobench::cli {

void AddSchemaCommand(CLI::App& app, const GlobalOptions& /*global*/, int& exit_code) {
  auto markdown = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand(
      "schema", "Print the scenario JSON Schema, or with --markdown the field reference");
  cmd->add_flag("--markdown", *markdown,
                "print the reference of every scenario field (docs/scenarios.md) instead");
  cmd->callback([markdown, &exit_code] {
    if (*markdown) {
      std::cout << scenario::SchemaReference(scenario::ScenarioSchema::Get().json());
    } else {
      // the file itself, so an editor's copy keeps its layout
      std::ifstream in(scenario::SchemaDir() / "scenario.schema.json");
      std::cout << in.rdbuf();
    }
    exit_code = 0;
  });
}

}  // namespace solobench::cli
