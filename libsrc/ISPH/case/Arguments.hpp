#pragma once
// The command line every application shares (OpenFOAM style: -case DIR, -help), parsed with
// Boost.ProgramOptions; `-case` and `--case` are both accepted.

#include <boost/program_options.hpp>

#include <string>
#include <vector>

namespace ISPH
{

class Arguments
{
public:
    /// `extra` adds application options; `positional` names the words the application takes
    /// besides options, in order (all required). Prints usage and exits 0 on -help; prints the
    /// error and exits 1 on a bad command line (an unknown option, a missing or stray word, an
    /// empty -case).
    Arguments(int argc, char** argv, const std::string& application, const std::string& purpose,
              const boost::program_options::options_description& extra =
                  boost::program_options::options_description(),
              const std::vector<std::string>& positional = {});

    const std::string& caseDir() const { return caseDir_; }
    const boost::program_options::variables_map& options() const { return options_; }
    bool has(const std::string& option) const { return options_.count(option) > 0; }
    /// The positional word called `name`.
    std::string positional(const std::string& name) const
    {
        return options_[name].as<std::string>();
    }

private:
    std::string caseDir_ = ".";
    boost::program_options::variables_map options_;
};

/// Prints the application banner (name, case, date) to stdout.
void printBanner(const std::string& application, const std::string& caseDir);

} // namespace ISPH
