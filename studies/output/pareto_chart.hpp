#pragma once
// The effects of a two-level plan as a Pareto chart, as FrF2 and Minitab draw it: one
// horizontal bar of |effect| per effect, the largest on top, each labelled with its name and
// signed value, and Lenth's margins as vertical lines: a bar past SME stands out even with
// every effect tested at once, one between ME and SME only when tested alone.

#include <optional>
#include <string>

#include "doe/effects.hpp"
#include "doe/lenth.hpp"

namespace cdpr::studies {

struct ParetoChart {
  std::string name;      ///< DIR/NAME.dat and DIR/NAME.gp
  std::string title;
  std::string quantity;  ///< what the effects act on, with the axis' unit: "the global index (mm)"
  double scale = 1.0;    ///< from the effects' unit to the axis' (1e3: m to mm)
};

/// Writes NAME.dat (rank, |effect|, effect, label: by |effect| descending, ties in table
/// order, scaled) and NAME.gp, rendered when gnuplot is installed; the ME and SME lines
/// when `lenth` is given (in the effects' unit). Returns true when the PNG was rendered.
bool write_pareto_chart(const std::string& dir, const ParetoChart& chart, const doe::EffectTable& effects,
                        const std::optional<doe::LenthResult>& lenth);

}  // namespace cdpr::studies
