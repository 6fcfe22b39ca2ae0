#pragma once
// Fault injection for the kill tests: the process kills itself with SIGKILL at a chosen moment
// of a run (inside a write, in the middle of a step), so that what a kill leaves behind can be
// tested at that moment every time, without timing.

namespace ISPH
{

/// A moment named `point` has come: when the environment variable ISPH_KILL_AT is
/// "<point>:<n>", the process sends itself SIGKILL the n-th time it passes `point` (counting
/// from 1). Without ISPH_KILL_AT it does nothing. The points are listed in README.md (Tests).
void killPoint(const char* point);

} // namespace ISPH
