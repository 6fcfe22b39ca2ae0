#pragma once
// Time folders of a case, named like OpenFOAM's ("0", "0.05", "1.2").

#include "ISPH/core/Types.hpp"

#include <string>
#include <vector>

namespace ISPH
{

struct TimeFolder
{
    scalar value;
    std::string name;
};

/// Folders of caseDir whose name is a number, sorted by value. With `withFile`, only those
/// that contain that file (e.g. "particles.vtp").
std::vector<TimeFolder> listTimeFolders(const std::string& caseDir,
                                        const std::string& withFile = "");

/// The folder name of a time, as OpenFOAM's general format with `precision` significant
/// digits: timeName(0.05, 6) == "0.05", timeName(1, 6) == "1", timeName(1e-5, 6) == "1e-05".
std::string timeName(scalar time, int precision);

} // namespace ISPH
