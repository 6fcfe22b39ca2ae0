#pragma once
// Plots of the post-processors: each writes a gnuplot script beside its .dat files and runs it
// when gnuplot is on PATH (Debian package gnuplot-nox), so the PNGs come from a real plotting
// tool; without gnuplot the script stays for later (`gnuplot <script>` in that folder).

#include <string>

namespace ISPH
{

/// Writes `script` to <directory>/<name> and, when gnuplot is on PATH, runs it in `directory`
/// (its output and errors go to <name>.log). Returns true when gnuplot ran and succeeded.
bool plotWithGnuplot(const std::string& directory, const std::string& name,
                     const std::string& script);

} // namespace ISPH
