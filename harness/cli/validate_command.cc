// `solobench validate FILE…`: exit 0, or 2 with one line per problem.
#include <iostream>

#include "harness/cli/cli.h"
#include "harness/scenario/validate.h"

namespace solobench::cli {

void AddValidateCommand(CLI::App& app, const GlobalOptions& global, int& exit_code) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto* cmd = app.add_subcommand(
      "validate", "Check scenario files (schema, extends, overrides, sweeps) without running");
  cmd->add_option("files", *files, "scenario files")->required();
  cmd->callback([files, &global, &exit_code] {
    exit_code = scenario::ValidateFiles(*files, global.robots_dir, std::cout);
  });
}

}  // namespace solobench::cli
