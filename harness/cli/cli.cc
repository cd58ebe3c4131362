#include "harness/cli/cli.h"

#include <iostream>

#include "harness/core/output_file.h"
#include "harness/policy/backends.h"
#include "robots/robot_spec.h"

namespace solobench::cli {

int Main(int argc, char** argv) {
  policy::RegisterBackends();
  CLI::App app{
      "solobench: headless evaluation harness for solo8 / solo9 / solo12 locomotion in Bullet"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "solobench " SOLOBENCH_VERSION);
  GlobalOptions global;
  global.robots_dir = robots::DefaultRobotsDir();
  app.add_option("--robots-dir", global.robots_dir,
                 "folder holding <robot>/robot.json (default: $SOLOBENCH_ROBOTS_DIR or the "
                 "source tree's robots/)")
      ->check(CLI::ExistingDirectory);
  int exit_code = 0;
  AddRunCommand(app, global, exit_code);
  AddValidateCommand(app, global, exit_code);
  AddCheckCommand(app, global, exit_code);
  AddSchemaCommand(app, global, exit_code);
  AddReportCommand(app, global, exit_code);
  AddRenderCommand(app, global, exit_code);
  AddTrainCommand(app, global, exit_code);
  AddPolicyCommand(app, global, exit_code);
  AddRobotsCommand(app, global, exit_code);
  AddStandCommand(app, global, exit_code);
  AddBenchCommand(app, global, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" of CLI11's that exit 0; every other one is bad input
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  } catch (const core::WriteError& e) {
    std::cerr << "solobench: error: " << e.what() << "\n";
    return kExitWriteFailed;
  } catch (const std::bad_alloc&) {
    std::cerr << "solobench: error: out of memory\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "solobench: error: " << e.what() << "\n";
    return kExitBadInput;
  }
  return exit_code;
}

}  // namespace solobench::cli
