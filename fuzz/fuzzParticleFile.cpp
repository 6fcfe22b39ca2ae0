// libFuzzer target: the particles.vtp reader (fuzz/ParticleFileEntry.cpp).
#include "FuzzEntries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return ISPH::fuzz::particleFile(data, size);
}
