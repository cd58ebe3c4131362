// `solobench validate FILE…`: builds the Plan a run would build (every file, every sweep
// combination, every robot model and policy file they name) and prints its problems, one line
// each; exit 0, or 2 when there is any.
#include <iostream>

#include "harness/cli/cli.h"
#include "harness/run/plan.h"

namespace solobench::cli {

void AddValidateCommand(CLI::App& app, const GlobalOptions& global, int& exit_code) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto sets = std::make_shared<std::vector<std::string>>();
  auto* cmd = app.add_subcommand("validate",
                                 "Check scenario files (schema, extends, overrides, sweeps, "
                                 "robots, policies) without running");
  cmd->add_option("files", *files, "scenario files")->required();
  cmd->add_option("--set", *sets, "override a field: PATH=VALUE, as `run --set`");
  cmd->callback([files, sets, &global, &exit_code] {
    run::PlanOptions options;
    options.sets = *sets;
    options.robots_dir = global.robots_dir;
    const run::Plan plan = run::MakePlan({files->begin(), files->end()}, options);
    for (const auto& line : plan.problems) std::cout << line << "\n";
    exit_code = plan.problems.empty() ? 0 : 2;
  });
}

}  // namespace solobench::cli
