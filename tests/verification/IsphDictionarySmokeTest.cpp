// isphDictionary on a copy of a tutorial's controlDict: -set, then -value reads the value back,
// and an unknown entry is an error that names the file and the keyword.

#include "TutorialCase.hpp"

#include <gtest/gtest.h>

#include <string>

using ISPH::testing::TutorialCase;

// `-entry endTime -set 10` changes only the endTime line (comments and layout stay), and
// `-entry endTime -value` prints 10.
TEST(TutorialSmoke, IsphDictionarySetsAndReadsBack)
{
    TutorialCase tutorial("verification/taylorGreen");
    const std::string controlDict = "'" + tutorial.path("system/controlDict") + "'";
    std::string expected = tutorial.text("system/controlDict");
    const std::string endTime = "endTime         1;";
    ASSERT_NE(expected.find(endTime), std::string::npos)
        << "the tutorial no longer writes '" << endTime << "'";
    expected.replace(expected.find(endTime), endTime.size(), "endTime         10;");

    ASSERT_EQ(tutorial.run("isphDictionary", controlDict + " -entry endTime -set 10"), 0)
        << tutorial.log("isphDictionary");
    EXPECT_EQ(tutorial.text("system/controlDict"), expected);
    ASSERT_EQ(tutorial.run("isphDictionary", controlDict + " -entry endTime -value"), 0)
        << tutorial.log("isphDictionary");
    EXPECT_EQ(tutorial.log("isphDictionary"), "10\n");
}

// An unknown entry: exit status 1, the message names system/controlDict and the keyword, and a
// -set of it leaves the file as it was.
TEST(TutorialSmoke, IsphDictionaryUnknownEntry)
{
    TutorialCase tutorial("verification/taylorGreen");
    const std::string controlDict = "'" + tutorial.path("system/controlDict") + "'";
    const std::string before = tutorial.text("system/controlDict");
    for (const char* action : {"-value", "-set 10"})
    {
        EXPECT_EQ(
            tutorial.run("isphDictionary", controlDict + " -entry endTim " + std::string(action)),
            1);
        const std::string log = tutorial.log("isphDictionary");
        EXPECT_NE(log.find("system/controlDict:"), std::string::npos) << log;
        EXPECT_NE(log.find("keyword 'endTim' not found"), std::string::npos) << log;
        EXPECT_NE(log.find("did you mean 'endTime'?"), std::string::npos) << log;
    }
    EXPECT_EQ(tutorial.text("system/controlDict"), before);
}
