#include "app/analyze_command.hpp"
#include "app/run_cli.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <sstream>
#include <cctype>
#include <functional>
#include <stdexcept>

#include "app/bench_command.hpp"
#include "app/calibrate_command.hpp"
#include "app/compensate_command.hpp"
#include "app/import_command.hpp"
#include "app/view_command.hpp"
#include "app/point_command.hpp"
#include "app/run_command.hpp"
#include "studies/output/gnuplot.hpp"
#include "app/study_command.hpp"
#include "engine/cluster.hpp"
#include "engine/interruption.hpp"
#include "engine/version.hpp"

namespace cdpr::app {

std::vector<std::string> join_negative_values(const std::vector<std::string>& args) {
  std::vector<std::string> joined;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool long_option = a.size() > 2 && a.compare(0, 2, "--") == 0 &&
                             a.find('=') == std::string::npos;
    if (long_option && i + 1 < args.size()) {
      const std::string& next = args[i + 1];
      const bool negative_number =
          next.size() >= 2 && next[0] == '-' &&
          (std::isdigit(static_cast<unsigned char>(next[1])) || next[1] == '.');
      if (negative_number) {
        joined.push_back(a + "=" + next);
        ++i;
        continue;
      }
    }
    joined.push_back(a);
  }
  return joined;
}

namespace {

// The first word of `args` that should name a subcommand of the command before it and does
// not, with the names it could be; empty when every such word is known.
std::string unknown_command(const CLI::App& app, const std::vector<std::string>& args) {
  const CLI::App* current = &app;
  std::string path = "cdpr";
  for (const std::string& word : args) {
    const std::vector<const CLI::App*> subs = current->get_subcommands({});
    if (subs.empty() || word.empty() || word[0] == '-') break;
    const CLI::App* next = nullptr;
    std::string known;
    for (const CLI::App* sub : subs) {
      known += (known.empty() ? "" : ", ") + sub->get_name();
      if (sub->get_name() == word) next = sub;
    }
    if (!next) {
      return fmt::format("unknown command \"{}\" for {} (expected one of: {}; see {} --help)", word, path, known, path);
    }
    current = next;
    path += " " + word;
  }
  return "";
}

// CLI11 names extra arguments in the reversed order it was given them: put them back.
std::string in_typed_order(const std::string& message) {
  const std::size_t colon = message.find(": ");
  if (colon == std::string::npos) return message;
  std::vector<std::string> words;
  std::istringstream list(message.substr(colon + 2));
  for (std::string w; list >> w;) words.push_back(w);
  std::reverse(words.begin(), words.end());
  return fmt::format("unexpected arguments: {} (see --help)", fmt::join(words, " "));
}

// Several processes started by mpirun or srun share one job only in `cdpr run`, and only
// when built with MPI; anything else would have each rank redo the whole work and write
// over the others' files.
std::string launcher_misuse(const CLI::App& app) {
  const int ranks = engine::launcher_ranks();
  if (ranks <= 1) return "";
  if (!app.got_subcommand("run")) {
    return fmt::format("started as {} processes by an MPI launcher: only `cdpr run PLAN.toml` is distributed; run the "
                       "other commands as one process",
                       ranks);
  }
  if (!engine::built_with_mpi()) {
    return fmt::format("started as {} processes by an MPI launcher, but this cdpr was built without MPI "
                       "(CDPR_WITH_MPI=OFF): install libopenmpi-dev and rebuild, or run it as one process",
                       ranks);
  }
  return "";
}

}  // namespace

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{"cdpr: pose errors of cable-driven parallel robots with pulleys and elastic "
               "cables (extended elasto-geometric model, design of experiments, sensitivity)",
               "cdpr"};
  app.require_subcommand(1);
  app.set_version_flag("--version", engine::version_line(), "the version, git commit, compiler and build type");
  std::vector<std::function<int(std::ostream&)>> commands;
  commands.push_back(add_point_command(app));
  commands.push_back(add_compensate_command(app));
  commands.push_back(add_calibrate_command(app));
  commands.push_back(add_bench_command(app));
  commands.push_back(add_study_commands(app));
  commands.push_back(add_run_command(app));
  commands.push_back(add_analyze_command(app));
  commands.push_back(add_import_command(app));
  commands.push_back(add_view_command(app));

  if (const std::string unknown = unknown_command(app, args); !unknown.empty()) {
    err << "error: " << unknown << '\n';
    return 2;
  }
  std::vector<std::string> reversed = join_negative_values(args);
  std::reverse(reversed.begin(), reversed.end());  // CLI11 takes them last-first
  try {
    app.parse(reversed);
  } catch (const CLI::ExtrasError& e) {
    err << "error: " << in_typed_order(e.what()) << '\n';
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    return app.exit(e, out, err);
  }
  if (const std::string misuse = launcher_misuse(app); !misuse.empty()) {
    err << "error: " << misuse << '\n';
    return 2;
  }
  try {
    const studies::FigureWait figures;  // every PNG a command queued exists when it returns
    for (const auto& command : commands) {
      const int code = command(out);
      if (code >= 0) return code;
    }
  } catch (const engine::Interrupted& e) {
    err << "\n" << e.what() << '\n';
    return 130;
  } catch (const std::invalid_argument& e) {
    err << "error: " << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    err << "error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

}  // namespace cdpr::app
