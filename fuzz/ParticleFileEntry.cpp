#include "FuzzEntries.hpp"

#include "ISPH/core/Error.hpp"
#include "ISPH/io/ParticleIO.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace ISPH::fuzz
{

namespace
{

/// The temporary particle file the inputs are written to (one per process, removed after each
/// input).
const std::string& particlePath()
{
    static const struct File
    {
        std::string path;
        File()
            : path((std::filesystem::temp_directory_path() /
                    ("isph_fuzz_particles_" + std::to_string(::getpid()) + ".vtp"))
                       .string())
        {
        }
        ~File()
        {
            std::error_code ignored;
            std::filesystem::remove(path, ignored);
        }
    } file;
    return file.path;
}

[[noreturn]] void inconsistent(const char* what)
{
    std::fprintf(stderr, "fuzz particle file: %s\n", what);
    std::abort();
}

} // namespace

int particleFile(const std::uint8_t* data, std::size_t size, bool* refused)
{
    if (refused)
    {
        *refused = false;
    }
    const std::string& path = particlePath();
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
        if (!out)
        {
            inconsistent("cannot write the temporary file");
        }
    }
    try
    {
        scalar time = -1;
        long timeIndex = -1;
        const ParticleSet particles = readParticles(path, &time, &timeIndex);
        const std::size_t n = particles.size();
        if (particles.z.size() != n || particles.p.size() != n || particles.kind.size() != n ||
            particles.patch.size() != n || particles.id.size() != n)
        {
            inconsistent("arrays of different sizes");
        }
        for (std::size_t i = 0; i < n; ++i)
        {
            const auto patch = particles.patch[i];
            if (patch != ParticleSet::noPatch &&
                (patch < 0 || static_cast<std::size_t>(patch) >= particles.patchNames.size()))
            {
                inconsistent("a patch index outside patchNames");
            }
        }
        const std::vector<scalar> surface = readParticleArray(path, "freeSurface");
        if (!surface.empty() && surface.size() != n)
        {
            inconsistent("an extra array of another size than the particle count");
        }
    }
    catch (const FatalError& error)
    {
        if (refused)
        {
            *refused = true;
        }
        if (std::getenv("ISPH_FUZZ_VERBOSE"))
        {
            std::fprintf(stderr, "FatalError: %s\n", error.what());
        }
    }
    // Removed at once: libFuzzer ends the process without running static destructors.
    std::error_code ignored;
    std::filesystem::remove(path, ignored);
    return 0;
}

} // namespace ISPH::fuzz
