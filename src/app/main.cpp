// psph: the command line. Parses options, starts MPI (if mpirun or srun launched it), runs a
// parameter file, and turns errors into one printed line and an exit status: 0 finished, 2 bad
// input, 3 failed run (or out of memory), 4 stopped by SIGTERM/SIGINT/SIGUSR1 after writing a
// restart set (resubmit with -r), 5 ended at once by a second SIGTERM/SIGINT
// (restart_signals.hpp), 1 internal error.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "psph/app/openmp_wait_policy.hpp"
#include "psph/app/run.hpp"
#include "psph/core/error.hpp"
#include "psph/params/docs.hpp"
#include "psph/ranks/mpi_session.hpp"

namespace {

// Exit status of a run that wrote a restart set on a stop signal and is to be resubmitted.
constexpr int exit_stopped = 4;

struct Options {
  psph::RunOptions run;
  bool print_params = false;
  bool print_params_markdown = false;
};

int report(int rank, int status, const char* kind, const char* what) {
  if (rank == 0) std::fprintf(stderr, "psph: %s: %s\n", kind, what);
  return status;
}

int run_guarded(const Options& opt, const psph::MpiSession& mpi) {
  const int rank = mpi.world_rank();
  try {
    if (opt.print_params) return std::fputs(psph::params::print_params().c_str(), stdout), 0;
    if (opt.print_params_markdown)
      return std::fputs(psph::params::parameters_markdown().c_str(), stdout), 0;
    const psph::RunEnd end = psph::run_parameter_file(opt.run, mpi.world());
    return end == psph::RunEnd::stopped ? exit_stopped : 0;
  } catch (const psph::InputError& e) {
    return report(rank, 2, "error", e.what());
  } catch (const psph::RunError& e) {
    return report(rank, 3, "run stopped", e.what());
  } catch (const std::exception& e) {
    return report(rank, 1, "internal error", e.what());
  }
}

}  // namespace

int main(int argc, char** argv) {
  psph::choose_openmp_wait_policy(argv);
  CLI::App app{"psph: Lagrangian SPH (Hopkins 2012) with MPI.\n"
               "Run as: mpirun -np N psph run.param"};
  Options opt;
  app.set_version_flag("--version", std::string("psph ") + PSPH_VERSION);
  app.add_option("param_file", opt.run.param_file,
                 "GADGET-style parameter file (Key value, % comments)");
  app.add_flag("-r,--restart", opt.run.restart,
               "continue from the restart set in OutputDir/restart (GADGET's RestartFlag 1); "
               "any rank count");
  app.add_flag("--print-params", opt.print_params,
               "print every parameter with its default, unit and meaning, as a parameter file");
  app.add_flag("--print-params-markdown", opt.print_params_markdown,
               "print the parameter reference (docs/parameters.md)");
  CLI11_PARSE(app, argc, argv);
  if (opt.run.param_file.empty() && !opt.print_params && !opt.print_params_markdown) {
    std::fputs(app.help().c_str(), stderr);
    return 2;
  }

  const psph::MpiSession mpi(argc, argv, psph::MpiSession::Start::when_launched);
  return run_guarded(opt, mpi);
}
