#include "ISPH/core/Error.hpp"

#include <iostream>

namespace ISPH
{

void printFatalError(const std::exception& error)
{
    std::cerr << "\n--> ISPH FATAL ERROR:\n    " << error.what() << "\n" << std::endl;
}

} // namespace ISPH
