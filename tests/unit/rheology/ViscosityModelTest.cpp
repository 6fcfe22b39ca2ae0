// The viscosity models of constant/transportProperties (rheology/): selection by name with
// Newtonian as the default, the Papanastasiou limits of eqs. 34 and 40 (Newtonian as m -> 0,
// Bingham as m grows), Herschel-Bulkley, the nuMax cap, and the errors naming file, line and
// keyword.

#include "../dictionary/DictionaryTestSupport.hpp"

#include "ISPH/particles/Phases.hpp"
#include "ISPH/rheology/Papanastasiou.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace ISPH;
using ISPH::test::contains;
using ISPH::test::fatalMessage;

namespace
{

const scalar muB = 0.1, tauY = 2; // Pa s, Pa (the Bingham Poiseuille case)

/// The phases of transportProperties text (phases (mud); mud { ... }).
Phases phasesOf(const std::string& mudEntries)
{
    return Phases(Dictionary::readString("phases (mud);\nmud\n{\n" + mudEntries + "}\n",
                                         "constant/transportProperties"));
}

std::string binghamEntries(scalar m, const std::string& extra = "")
{
    return "    rho 1240;\n    viscosityModel BinghamPapanastasiou;\n    muB " + formatScalar(muB) +
           ";\n    tauY " + formatScalar(tauY) + ";\n    m " + formatScalar(m) + ";\n" + extra;
}

std::string errorOf(const std::string& mudEntries)
{
    return fatalMessage([&] { phasesOf(mudEntries); });
}

} // namespace

// A phase with only nu is Newtonian: mu = rho nu exactly at every shear rate, and the case
// counts as Newtonian (the solver then builds no rheology).
TEST(ViscosityModel, PhaseWithOnlyNuIsNewtonian)
{
    const Phases phases = phasesOf("    rho 1000;\n    nu 1e-6;\n");
    const ViscosityModel& model = *phases[0].viscosity;
    EXPECT_EQ(model.type(), "Newtonian");
    EXPECT_TRUE(model.newtonian());
    EXPECT_TRUE(phases.newtonian());
    for (scalar gammaDot : {0.0, 1e-3, 1.0, 1e4})
    {
        EXPECT_EQ(model.mu(gammaDot), 1000 * 1e-6) << "gammaDot = " << gammaDot;
    }
    EXPECT_EQ(phases[0].nu, 1e-6);
    EXPECT_EQ(phasesOf("    rho 1000;\n    viscosityModel Newtonian;\n    nu 1e-6;\n")[0].nu, 1e-6);
}

// Papanastasiou tends to the Newtonian fluid of viscosity mu_B as m -> 0: exactly mu_B at
// m = 0, and |mu - mu_B| <= tau_y m (since (1 - e^-x)/x <= 1) at m = 1e-3 and 1e-9 s for
// gammaDot from 0 to 1e4 1/s; the bound is reached at gammaDot = 0 (mu = mu_B + tau_y m).
TEST(ViscosityModel, PapanastasiouTendsToNewtonianAsMGoesToZero)
{
    EXPECT_FALSE(phasesOf(binghamEntries(0)).newtonian()); // still a rheology model
    for (scalar gammaDot : {0.0, 1e-3, 1.0, 1e4})
    {
        EXPECT_EQ(phasesOf(binghamEntries(0))[0].viscosity->mu(gammaDot), muB);
    }
    for (scalar m : {1e-3, 1e-9})
    {
        const Phases phases = phasesOf(binghamEntries(m));
        for (scalar gammaDot : {0.0, 1e-3, 1.0, 1e4})
        {
            const scalar mu = phases[0].viscosity->mu(gammaDot);
            EXPECT_GE(mu, muB);
            EXPECT_LE(mu - muB, tauY * m * (1 + 1e-12))
                << "m = " << m << ", gammaDot = " << gammaDot;
        }
        EXPECT_NEAR(phases[0].viscosity->mu(0), muB + tauY * m, 1e-15) << "m = " << m;
    }
}

// As m grows the stress mu gammaDot tends to Bingham's tau_y + mu_B gammaDot (eq. 28) at every
// gammaDot > 0: the error tau_y exp(-m gammaDot) falls with m at gammaDot = 0.05 1/s (m = 10,
// 100, 1000 s: 1.2, 1.3e-2, 3.9e-22 Pa), and at m = 1e4 s it is below 1e-12 relative for
// gammaDot >= 0.01 1/s (m gammaDot >= 100).
TEST(ViscosityModel, PapanastasiouTendsToBinghamAsMGrows)
{
    const auto stressError = [](scalar m, scalar gammaDot)
    {
        const scalar mu = phasesOf(binghamEntries(m))[0].viscosity->mu(gammaDot);
        return std::abs(mu * gammaDot - (tauY + muB * gammaDot));
    };
    scalar previous = 10 * tauY;
    for (scalar m : {10.0, 100.0, 1000.0})
    {
        const scalar error = stressError(m, 0.05);
        EXPECT_NEAR(error, tauY * std::exp(-m * 0.05), 1e-12 * tauY) << "m = " << m;
        EXPECT_LT(error, previous) << "m = " << m;
        previous = error;
    }
    for (scalar gammaDot : {0.01, 0.1, 1.0, 100.0})
    {
        EXPECT_LE(stressError(1e4, gammaDot), 1e-12 * (tauY + muB * gammaDot))
            << "gammaDot = " << gammaDot;
    }
}

// The largest viscosity (the explicit time-step bound) is mu_B + tau_y m; nuMax caps it:
// mu <= rho nuMax at every shear rate, uncapped where mu_BP is below the cap.
TEST(ViscosityModel, NuMaxCapsTheApparentViscosity)
{
    const Phases plain = phasesOf(binghamEntries(100));
    EXPECT_EQ(plain[0].viscosity->muMax(), muB + tauY * 100);
    EXPECT_EQ(plain[0].nu, (muB + tauY * 100) / 1240);
    const Phases capped = phasesOf(binghamEntries(100, "    nuMax 0.01;\n"));
    EXPECT_EQ(capped[0].viscosity->mu(0), 1240 * 0.01);
    EXPECT_EQ(capped[0].viscosity->muMax(), 1240 * 0.01);
    EXPECT_EQ(capped[0].viscosity->mu(1.0), plain[0].viscosity->mu(1.0)); // 2.1 < 12.4 Pa s
}

// Herschel-Bulkley-Papanastasiou: n = 1, K = mu_B is the Bingham model (1e-14 relative);
// n = 0.5 gives K gammaDot^-0.5 + tau_y (1 - e^{-m gammaDot}) / gammaDot, capped by nuMax as
// gammaDot -> 0.
TEST(ViscosityModel, HerschelBulkleyPapanastasiou)
{
    const Phases bingham = phasesOf(binghamEntries(100));
    const Phases hb1 = phasesOf("    rho 1240;\n    viscosityModel HerschelBulkleyPapanastasiou;\n"
                                "    K 0.1;\n    n 1;\n    tauY 2;\n    m 100;\n");
    for (scalar gammaDot : {0.0, 1e-3, 1.0, 1e3})
    {
        const scalar expected = bingham[0].viscosity->mu(gammaDot);
        EXPECT_NEAR(hb1[0].viscosity->mu(gammaDot), expected, 1e-14 * expected);
    }
    const Phases hb = phasesOf("    rho 1240;\n    viscosityModel HerschelBulkleyPapanastasiou;\n"
                               "    K 0.4;\n    n 0.5;\n    tauY 2;\n    m 100;\n    nuMax 1;\n");
    const ViscosityModel& model = *hb[0].viscosity;
    EXPECT_EQ(model.type(), "HerschelBulkleyPapanastasiou");
    EXPECT_NEAR(model.mu(4.0), 0.4 / 2 + papanastasiouYieldViscosity(4.0, 2, 100), 1e-14);
    EXPECT_NEAR(model.mu(4.0), 0.2 + 0.5, 1e-14);
    EXPECT_EQ(model.mu(0), 1240.0);
    EXPECT_EQ(model.muMax(), 1240.0);
}

// Errors name the file, line and keyword: an unknown model (listing the valid ones), a missing
// coefficient, a negative one, a non-positive n or nuMax, and a Herschel-Bulkley fluid with
// n != 1 without the cap it needs.
TEST(ViscosityModel, ErrorsNameFileLineAndKeyword)
{
    std::string message = errorOf("    rho 1240;\n    viscosityModel Casson;\n");
    EXPECT_TRUE(contains(message, "constant/transportProperties:5: keyword 'viscosityModel'"));
    EXPECT_TRUE(contains(message, "unknown viscosity model 'Casson'"));
    EXPECT_TRUE(contains(message, "BinghamPapanastasiou HerschelBulkleyPapanastasiou Newtonian"));

    message = errorOf("    rho 1240;\n    viscosityModel BinghamPapanastasiou;\n    tauY 2;\n"
                      "    m 100;\n");
    EXPECT_TRUE(contains(message, "constant/transportProperties:2: keyword 'muB' not found"))
        << message;

    message = errorOf("    rho 1240;\n    viscosityModel BinghamPapanastasiou;\n    muB 0.1;\n"
                      "    tauY -2;\n    m 100;\n");
    EXPECT_TRUE(contains(message, "constant/transportProperties:7: keyword 'tauY'"));
    EXPECT_TRUE(contains(message, "must not be negative"));

    message = errorOf(binghamEntries(100, "    nuMax 0;\n"));
    EXPECT_TRUE(contains(message, "constant/transportProperties:9: keyword 'nuMax'"));
    EXPECT_TRUE(contains(message, "must be positive"));

    message = errorOf("    rho 1240;\n    viscosityModel HerschelBulkleyPapanastasiou;\n"
                      "    K 0.4;\n    n 0;\n    tauY 2;\n    m 100;\n    nuMax 1;\n");
    EXPECT_TRUE(contains(message, "constant/transportProperties:7: keyword 'n'"));

    message = errorOf("    rho 1240;\n    viscosityModel HerschelBulkleyPapanastasiou;\n"
                      "    K 0.4;\n    n 0.5;\n    tauY 2;\n    m 100;\n");
    EXPECT_TRUE(contains(message, "constant/transportProperties:5: keyword 'viscosityModel'"));
    EXPECT_TRUE(contains(message, "needs the cap nuMax"));

    message = errorOf("    rho 1000;\n    nu -1;\n");
    EXPECT_TRUE(contains(message, "constant/transportProperties:5: keyword 'nu'"));
}
