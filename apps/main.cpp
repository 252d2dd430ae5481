// fluidize: the command-line entry point. Each subcommand lives in its own file.
#include <CLI/CLI.hpp>
#include <Kokkos_Core.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "apps/cli_errors.hpp"
#include "apps/commands.hpp"
#include "fluidize_version.hpp"

int main(int argc, char** argv) {
  // Kokkos's own options (--kokkos-threads=N, ...) may stand anywhere; they go to Kokkos, the
  // rest to the command line below.
  std::vector<char*> kokkos_args{argv[0]}, args{argv[0]};
  for (int k = 1; k < argc; ++k) (std::string(argv[k]).rfind("--kokkos-", 0) == 0 ? kokkos_args : args).push_back(argv[k]);
  argc = static_cast<int>(args.size());
  argv = args.data();

  CLI::App app{"Fluidize: CFD-DEM of gas fluidization of fine ellipsoidal particles"};
  app.footer(std::string("Threads: OMP_NUM_THREADS, or --kokkos-threads=N anywhere on the line.\n") +
             fluidize::cli::exit_status_table);
  app.set_version_flag("--version", std::string(fluidize::version) + " (" + fluidize::git_commit + ")");
  app.require_subcommand(1);
  app.fallthrough(false);

  fluidize::cli::Commands commands;
  fluidize::cli::register_commands(app, commands);

  if (argc > 1 && argv[1][0] != '-' && !fluidize::cli::is_subcommand(app, argv[1])) {
    std::cerr << "fluidize: unknown subcommand '" << argv[1] << "'\nRun 'fluidize --help' for the list of subcommands.\n";
    return fluidize::cli::exit_usage;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "fluidize: " << e.what() << "\nRun 'fluidize --help' for the list of subcommands.\n";
    return fluidize::cli::exit_usage;
  }
  int kokkos_argc = static_cast<int>(kokkos_args.size());
  return fluidize::cli::run_selected(app, commands, kokkos_argc, kokkos_args.data());
}
