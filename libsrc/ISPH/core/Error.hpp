#pragma once
// The one exception type of libISPH. Applications catch it, print its message and exit non-zero.

#include <stdexcept>
#include <string>

namespace ISPH
{

/// An error the user can act on: bad input, a diverging run. The message is complete
/// (it names the file, line and keyword where there is one).
class FatalError : public std::runtime_error
{
public:
    explicit FatalError(const std::string& message) : std::runtime_error(message) {}
};

/// Prints "--> ISPH FATAL ERROR: <message>" to stderr; the applications' common catch.
void printFatalError(const std::exception& error);

} // namespace ISPH
