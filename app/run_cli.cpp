#include "app/run_cli.hpp"

#include <CLI/CLI.hpp>
#include <cctype>
#include <functional>
#include <stdexcept>

#include "app/bench_command.hpp"
#include "app/point_command.hpp"
#include "app/study_command.hpp"
#include "engine/interruption.hpp"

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

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{"cdpr: pose errors of cable-driven parallel robots with pulleys and elastic "
               "cables (extended elasto-geometric model, design of experiments, sensitivity)",
               "cdpr"};
  app.require_subcommand(1);
  std::vector<std::function<int(std::ostream&)>> commands;
  commands.push_back(add_point_command(app));
  commands.push_back(add_bench_command(app));
  commands.push_back(add_study_commands(app));

  if (!args.empty() && !args.front().empty() && args.front()[0] != '-') {
    std::string known;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known += (known.empty() ? "" : ", ") + sub->get_name();
    }
    bool found = false;
    for (const CLI::App* sub : app.get_subcommands({})) found |= sub->get_name() == args.front();
    if (!found) {
      err << "error: unknown command \"" << args.front() << "\" (expected one of: " << known
          << "; see cdpr --help)\n";
      return 2;
    }
  }
  std::vector<std::string> reversed = join_negative_values(args);
  std::reverse(reversed.begin(), reversed.end());  // CLI11 takes them last-first
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    return app.exit(e, out, err);
  }
  try {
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
