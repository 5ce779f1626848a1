// cohort: run, check and inspect component graphs.
#include <iostream>
#include <set>
#include <string>

#include "framework/cli/commands.h"
#include "framework/cli/plugins.h"
#include "framework/cli/version.h"

int main(int argc, char** argv) {
  cohort::Registry reg;
  cohort::register_all_components(reg);
  cohort::PluginHost plugins(reg);
  cohort::set_plugin_host(&plugins);
  for (const std::string& name : cohort::plugin_arguments(argc, argv)) {
    std::string error;
    const std::string path = cohort::PluginHost::resolve(name, "", error);
    if (error.empty()) error = plugins.load_named(path);
    if (!error.empty()) {
      std::cerr << "cohort: error: " << error << "\n";
      return cohort::kBadInput;
    }
  }

  CLI::App app{"cohort: a component framework for multi-robot formation control"};
  app.name("cohort");
  app.set_version_flag("--version", std::string("cohort ") + cohort::kVersion);
  app.require_subcommand(1);
  app.fallthrough(false);
  int exit_code = cohort::kOk;
  cohort::add_run_command(app, reg, exit_code);
  cohort::add_check_command(app, reg, exit_code);
  cohort::add_components_command(app, reg, exit_code);
  cohort::add_graph_command(app, reg, exit_code);
  cohort::add_info_command(app, exit_code);
  cohort::add_replay_command(app, reg, exit_code);
  cohort::add_rerun_command(app, reg, exit_code);
  cohort::add_idl_command(app, reg, exit_code);
  cohort::add_launch_command(app, reg, exit_code);
  cohort::add_record_command(app, reg, exit_code);
  cohort::add_merge_command(app, exit_code);
  cohort::add_report_commands(app, reg, exit_code);
  // Loaded above, before parsing; declared on every command that reads the registry.
  std::vector<std::string> plugin_values;
  const std::set<std::string> with_plugins = {"run",   "check", "components", "graph",  "replay",
                                              "rerun", "idl",   "launch",     "record", "export"};
  for (CLI::App* cmd : app.get_subcommands([](CLI::App*) { return true; }))  // export: not in a minimal build
    if (with_plugins.count(cmd->get_name()))
      cmd->add_option("--plugin", plugin_values,
                      "load a component library (repeatable; a bare name is looked up in COHORT_PLUGIN_PATH)")
          ->type_name("PATH")
          ->allow_extra_args(false);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message to stderr
    return cohort::kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "cohort: error: " << e.what() << "\n";
    return cohort::kFailure;
  }
  return exit_code;
}
