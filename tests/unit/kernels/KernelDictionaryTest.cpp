// Kernel::New: selection by name from the `kernel` sub-dictionary of system/isphSchemes, the
// defaults, and the errors for bad values (which must name the keyword).

#include "ISPH/core/Error.hpp"
#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/kernels/HybridKernel.hpp"
#include "ISPH/kernels/Kernel.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace ISPH;

namespace
{

const scalar dp = 0.01;

std::unique_ptr<Kernel> kernelFrom(const std::string& text)
{
    const Dictionary schemes = Dictionary::readString(text, "system/isphSchemes");
    return Kernel::New(schemes.subDict("kernel"), dp);
}

/// The message of the FatalError that creating the kernel from `text` throws ("" if none).
std::string errorFrom(const std::string& text)
{
    try
    {
        kernelFrom(text);
    }
    catch (const FatalError& error)
    {
        return error.what();
    }
    return "";
}

TEST(KernelNew, defaultsAreHybridWithSplineWeight01AndH13Dp)
{
    const auto kernel = kernelFrom("kernel { }");
    EXPECT_EQ(kernel->type(), "hybrid");
    EXPECT_DOUBLE_EQ(kernel->h(), 1.3 * dp);
    EXPECT_DOUBLE_EQ(dynamic_cast<const HybridKernel&>(*kernel).splineWeight(), 0.1);
}

TEST(KernelNew, eachTypeByNameWithHOverDp)
{
    for (const std::string type : {"cubicSpline", "hyperbolic", "hybrid", "WendlandC2"})
    {
        const auto kernel = kernelFrom("kernel { type " + type + "; hOverDp 1.5; }");
        EXPECT_EQ(kernel->type(), type);
        EXPECT_DOUBLE_EQ(kernel->h(), 1.5 * dp) << type;
        EXPECT_DOUBLE_EQ(kernel->supportRadius(), 3 * dp) << type;
    }
}

TEST(KernelNew, hybridReadsSplineWeight)
{
    const auto kernel = kernelFrom("kernel { type hybrid; splineWeight 0.2; }");
    EXPECT_DOUBLE_EQ(dynamic_cast<const HybridKernel&>(*kernel).splineWeight(), 0.2);
}

TEST(KernelNew, badValuesAreFatalNamingTheKeyword)
{
    const std::string unknown = errorFrom("kernel { type quintic; }");
    EXPECT_NE(unknown.find("type"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("quintic"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("WendlandC2"), std::string::npos) << unknown; // lists valid types

    const std::string hOverDp = errorFrom("kernel { hOverDp 0; }");
    EXPECT_NE(hOverDp.find("hOverDp"), std::string::npos) << hOverDp;
    // A huge support (hOverDp 1e6 overflowed the lattice sums' int indices) is refused.
    const std::string huge = errorFrom("kernel { hOverDp 1e6; }");
    EXPECT_NE(huge.find("hOverDp"), std::string::npos) << huge;
    EXPECT_NE(huge.find("(0, 5]"), std::string::npos) << huge;

    const std::string weight = errorFrom("kernel { type hybrid; splineWeight 1.5; }");
    EXPECT_NE(weight.find("splineWeight"), std::string::npos) << weight;
}

} // namespace
