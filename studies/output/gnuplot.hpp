#pragma once
// Figures: a gnuplot script per figure, always written, rendered to PNG when gnuplot is
// installed (the bootstrap script installs gnuplot-nox).

#include <string>

namespace cdpr::studies {

/// True when `gnuplot` is on PATH (checked once).
bool gnuplot_available();

/// Writes DIR/NAME.gp (the script should `set output "NAME.png"`; paths are relative to DIR)
/// and runs gnuplot in DIR when available. Returns true when the PNG was rendered.
bool write_figure(const std::string& dir, const std::string& name, const std::string& script);

/// Wall time this process has spent rendering figures with gnuplot, s (--timing).
double figure_seconds();

/// Quotes a string for a gnuplot script.
std::string gnuplot_quote(const std::string& text);

}  // namespace cdpr::studies
