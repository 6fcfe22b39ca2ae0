// Tests of reportUnused(): unused entries, "did you mean" suggestions, sub-dictionaries.

#include "DictionaryTestSupport.hpp"

#include <gtest/gtest.h>

#include <sstream>

using namespace ISPH;

TEST(DictionaryUnused, ReportsWithSuggestion)
{
    const Dictionary d = Dictionary::readString("FoamFile { version 2.0; }\n"
                                                "endTime 10;\n"
                                                "writeIntervall 0.1;\n"
                                                "somethingElse 1;\n"
                                                "deltat 1e-3;\n",
                                                "system/controlDict");
    d.get<scalar>("endTime");
    d.getOrDefault<scalar>("writeInterval", 1);
    d.found("deltaT");
    std::ostringstream out;
    EXPECT_EQ(d.reportUnused(out), 3);
    EXPECT_EQ(out.str(), "Warning: system/controlDict:3: unused keyword 'writeIntervall' (did you "
                         "mean 'writeInterval'?)\n"
                         "Warning: system/controlDict:4: unused keyword 'somethingElse'\n"
                         "Warning: system/controlDict:5: unused keyword 'deltat' (did you mean "
                         "'deltaT'?)\n");
}

TEST(DictionaryUnused, SubDictionaries)
{
    const Dictionary d = Dictionary::readString("used { a 1; b 2; inner { c 1; } }\n"
                                                "neverLookedUp { x 1; y 2; }\n"
                                                "p { q 1; }\n",
                                                "d");
    const Dictionary& used = d.subDict("used");
    used.get<scalar>("a");
    used.subDict("inner");
    d.findEntry("p");
    std::ostringstream out;
    EXPECT_EQ(d.reportUnused(out), 4);
    // 'b' is within edit distance 2 of the known 'a'.
    EXPECT_EQ(out.str(), "Warning: d:1: unused keyword 'b' (did you mean 'a'?)\n"
                         "Warning: d:1: unused keyword 'c'\n"
                         "Warning: d:2: unused keyword 'neverLookedUp'\n"
                         "Warning: d:3: unused keyword 'q'\n");
}

TEST(DictionaryUnused, EverythingUsedAndMacroSources)
{
    const Dictionary d = Dictionary::readString("defaults { nu 1e-6; }\n"
                                                "water { rho 1000; }\n"
                                                "mud { $defaults; rho $water.rho; }\n",
                                                "d");
    const Dictionary& mud = d.subDict("mud");
    mud.get<scalar>("nu");
    mud.get<scalar>("rho");
    std::ostringstream out;
    // The macro sources count as used, the copies in mud were read.
    EXPECT_EQ(d.reportUnused(out), 0) << out.str();
    EXPECT_EQ(out.str(), "");
}

TEST(DictionaryUnused, SuggestionDistanceLimit)
{
    const Dictionary d = Dictionary::readString("abc 1;\nverylongkeywordname 2;\nxyz 3;\n", "d");
    d.found("abd");                   // distance 1 <= 2
    d.found("verylongkeywordnamexx"); // distance 2 <= max(2, 19/3 = 6)
    d.found("uvw");                   // distance 3 > 2
    std::ostringstream out;
    EXPECT_EQ(d.reportUnused(out), 3);
    EXPECT_EQ(out.str(), "Warning: d:1: unused keyword 'abc' (did you mean 'abd'?)\n"
                         "Warning: d:2: unused keyword 'verylongkeywordname' (did you mean "
                         "'verylongkeywordnamexx'?)\n"
                         "Warning: d:3: unused keyword 'xyz'\n");
}

// The layout of waveOverMud's blockParticlesDict: top-level lengths that only $macros in the
// regions name (in every macro form) count as used. An entry that neither a macro nor a reader
// names is reported, as blockParticles reports that tutorial's depthWater: its water box is
// written `max ($length 0.3)`, the sum depthMud + depthWater, which no macro can express.
TEST(DictionaryUnused, EntriesReadOnlyAsMacroSourcesAreNotReported)
{
    const Dictionary d =
        Dictionary::readString("dp          0.01;\n"
                               "depthWater  0.2;\n"
                               "depthMud    0.1;\n"
                               "length      10;\n"
                               "fluid\n"
                               "{\n"
                               "    mud   { max ($length $depthMud); }\n"
                               "    water { min (0 ${depthMud}); max ($:length 0.3); }\n"
                               "}\n"
                               "walls { top 0.5; flume { max ($length $..top); } }\n",
                               "system/blockParticlesDict");
    d.get<scalar>("dp");
    const Dictionary& fluid = d.subDict("fluid");
    fluid.subDict("mud").get<vector>("max");
    fluid.subDict("water").get<vector>("min");
    fluid.subDict("water").get<vector>("max");
    d.subDict("walls").subDict("flume").get<vector>("max");
    std::ostringstream out;
    EXPECT_EQ(d.reportUnused(out), 1);
    EXPECT_EQ(out.str(), "Warning: system/blockParticlesDict:2: unused keyword 'depthWater'\n");
}
