#pragma once
// A study as the command line sees it, without any command-line library: its name, its
// options (with their limits, checked before any work starts), the model flags it fixes
// itself, and how it runs. app/ turns each registered Study into a subcommand.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "studies/study_context.hpp"

namespace cdpr::studies {

/// One option of a study. Numbers are parsed strictly and checked against [min, max]
/// before the study starts; the message names the flag, the value and the limit.
struct StudyOption {
  /// Takes the text of an option the study parses itself (a name among choices); throws
  /// std::invalid_argument naming what is allowed.
  using Setter = std::function<void(const std::string& text)>;
  using Target = std::variant<double*, int*, std::size_t*, bool*, std::string*,
                              std::vector<double>*, Setter>;
  std::string flag;  ///< "--spacing"
  std::string help;
  Target target;
  std::string default_text;  ///< shown in --help for a Setter
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool exclusive_min = false;  ///< the value must exceed min (a spacing > 0)

  /// An option whose value must exceed `low` (e.g. a spacing > 0).
  static StudyOption above(std::string flag, std::string help, Target target, double low,
                           double high = std::numeric_limits<double>::infinity());
  /// An option whose value must lie in [low, high].
  static StudyOption within(std::string flag, std::string help, Target target, double low,
                            double high = std::numeric_limits<double>::infinity());
  /// A flag or text option (no numeric limit).
  static StudyOption plain(std::string flag, std::string help, Target target);
  /// A text the study parses with `set` (called only when the option is given).
  static StudyOption parsed(std::string flag, std::string help, Setter set, std::string default_text);
};

class Study {
 public:
  virtual ~Study() = default;
  /// Subcommand name: `cdpr study NAME` (or `cdpr NAME` when top_level()).
  virtual std::string name() const = 0;
  /// One line for --help.
  virtual std::string description() const = 0;
  /// Options, pointing into this object's settings (valid for its lifetime).
  virtual std::vector<StudyOption> options() { return {}; }
  /// Model flags (--robot, --joint, --h, --rp, --E) that the study sets itself: refused on
  /// its command line with fixed_reason() rather than accepted and ignored.
  virtual std::vector<std::string> fixed_model_flags() const { return {}; }
  virtual std::string fixed_reason() const { return {}; }
  /// The robot (preset name or file) the model flags start from (`--robot`'s default).
  virtual std::string default_robot() const { return "cdpr4"; }
  /// False for the paper's studies: they reproduce its three-cable model (best3) and
  /// refuse --cables all.
  virtual bool takes_every_cable() const { return true; }
  /// The model options the study starts from, before the command line (--strict, --no-strict).
  virtual core::ModelOptions model_defaults() const { return {}; }
  /// A command of its own (`cdpr check`) rather than `cdpr study NAME`.
  virtual bool top_level() const { return false; }
  /// Default output folder.
  virtual std::string default_out() const { return "out/" + name(); }
  /// Checks that need the robot (frame limits, memory), before any work.
  /// @throws std::invalid_argument naming the value and the limit.
  virtual void validate(const StudyContext& ctx) const { (void)ctx; }
  /// Computes and writes into ctx.out_dir. Returns the exit code (0: done).
  virtual int run(const StudyContext& ctx) = 0;
};

}  // namespace cdpr::studies
