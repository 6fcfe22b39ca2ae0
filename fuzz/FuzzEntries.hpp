#pragma once
// The entry points of the fuzz targets, shared by the libFuzzer executables (fuzz/, built with
// -DISPH_FUZZ=ON and clang) and by fuzzReplay (tests/, the normal build), which replays the
// regression corpus fuzz/regression/<target>/ through the same code without the fuzzer.
//
// Each takes one input and returns 0; `refused`, when given, is set to whether the input was
// refused with FatalError. Expected outcomes: the input is accepted, or
// ISPH::FatalError is thrown and caught. Anything else (another exception, a crash, a
// sanitizer report, a failed consistency check, which calls std::abort) is a bug. With the
// environment variable ISPH_FUZZ_VERBOSE set, the FatalError messages are printed on stderr.

#include <cstddef>
#include <cstdint>

namespace ISPH::fuzz
{

/// Parses the bytes as a dictionary (Dictionary::readString; a relative #include resolves in a
/// folder that does not exist), then runs the typed look-ups on every keyword, writes it back with
/// toString() and reads that again (the keywords must be the same) and reports the unused keywords.
int dictionary(const std::uint8_t* data, std::size_t size, bool* refused = nullptr);

/// Writes the bytes to a temporary particles.vtp and reads it with readParticles() and
/// readParticleArray(); a file that reads must give arrays of the particle count.
int particleFile(const std::uint8_t* data, std::size_t size, bool* refused = nullptr);

} // namespace ISPH::fuzz
