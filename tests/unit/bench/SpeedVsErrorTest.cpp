// The bookkeeping of bench/speedVsError (bench/SpeedVsError.hpp): the Pareto front of error
// against wall time, the CSV it writes, the error levels and the fastest run per level.

#include "SpeedVsError.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

using namespace ISPH::bench;

namespace
{

SweepRun run(const std::string& setting, double wall, double error, std::string status = "ok")
{
    SweepRun r;
    r.caseName = "tank";
    r.setting = setting;
    r.dp = 0.01;
    r.particles = 100;
    r.steps = 10;
    r.wallSeconds = wall;
    r.meanPpeIterations = 12.5;
    r.error = error;
    r.status = status;
    return r;
}

} // namespace

TEST(SpeedVsError, ParetoFrontKeepsTheUndominatedRunsByWallTime)
{
    const std::vector<SweepRun> runs = {run("slow accurate", 10, 0.001),
                                        run("dominated", 5, 0.1),
                                        run("fast rough", 1, 0.05),
                                        run("middle", 4, 0.01),
                                        run("same error, slower", 6, 0.01 * (1 + 1e-6)),
                                        run("failed", 0.5, 1e-9, "failed: blew up"),
                                        run("no error", 0.1, NAN)};
    const std::vector<std::size_t> front = paretoFront(runs);
    ASSERT_EQ(front.size(), 3u);
    EXPECT_EQ(runs[front[0]].setting, "fast rough");
    EXPECT_EQ(runs[front[1]].setting, "middle");
    EXPECT_EQ(runs[front[2]].setting, "slow accurate");
}

TEST(SpeedVsError, ParetoFrontOfNoSuccessfulRunIsEmpty)
{
    EXPECT_TRUE(paretoFront({}).empty());
    EXPECT_TRUE(paretoFront({run("failed", 1, 0.1, "failed: x")}).empty());
}

TEST(SpeedVsError, CsvHasAHeaderAndOneLinePerRunWithQuotedFields)
{
    const std::vector<SweepRun> runs = {run("a, b", 2, 0.5), run("c", 1, 0.25),
                                        run("d", 3, NAN, "failed: \"blew\" up")};
    std::ostringstream out;
    writeCsv(out, runs);
    std::istringstream in(out.str());
    std::string line;
    std::vector<std::string> lines;
    while (std::getline(in, line))
    {
        lines.push_back(line);
    }
    ASSERT_EQ(lines.size(), 4u);
    EXPECT_EQ(lines[0], csvHeader());
    // 100 particles x 10 steps in 2 s; "a, b" is slower and less accurate than "c": not on
    // the front.
    EXPECT_EQ(lines[1], "tank,\"a, b\",0.01,100,10,2.000,1000,500,12.50,0.5,0,ok");
    EXPECT_EQ(lines[2], "tank,c,0.01,100,10,1.000,1000,1000,12.50,0.25,1,ok");
    EXPECT_EQ(lines[3], "tank,d,0.01,100,10,3.000,1000,333.3,12.50,nan,0,"
                        "\"failed: \"\"blew\"\" up\"");
}

TEST(SpeedVsError, ErrorLevelsSpanTheErrorsAndTheFastestRunPerLevel)
{
    const std::vector<SweepRun> runs = {run("fast", 1, 0.03), run("slow", 8, 0.004),
                                        run("middle", 3, 0.012)};
    const std::vector<double> levels = errorLevels(runs);
    const std::vector<double> expected = {0.03, 0.02, 0.015, 0.01, 0.007, 0.005};
    ASSERT_EQ(levels.size(), expected.size());
    for (std::size_t i = 0; i < levels.size(); ++i)
    {
        EXPECT_DOUBLE_EQ(levels[i], expected[i]);
    }
    EXPECT_EQ(runs[fastestReaching(runs, 0.03)].setting, "fast");
    EXPECT_EQ(runs[fastestReaching(runs, 0.02)].setting, "middle");
    EXPECT_EQ(runs[fastestReaching(runs, 0.005)].setting, "slow");
    EXPECT_EQ(fastestReaching(runs, 0.001), runs.size());
    const std::string table = fastestTable(runs);
    EXPECT_NE(table.find("| 0.03 | fast |"), std::string::npos) << table;
    EXPECT_NE(table.find("| 0.02 | middle |"), std::string::npos) << table;
    // A run repeated at the next tighter level is shown at the looser one only.
    EXPECT_NE(table.find("| 0.01 | slow |"), std::string::npos) << table;
    EXPECT_EQ(table.find("| 0.015 |"), std::string::npos) << table;
    EXPECT_EQ(table.find("| 0.005 |"), std::string::npos) << table;
}

TEST(SpeedVsError, GnuplotScriptHasThePointsAndTheLabelledFront)
{
    const std::vector<SweepRun> runs = {run("fast", 1, 0.03), run("slow", 8, 0.004)};
    const std::string script = frontScript(runs, "tank", "error", "tank.png");
    EXPECT_NE(script.find("set output 'tank.png'"), std::string::npos);
    EXPECT_NE(script.find("set logscale xy"), std::string::npos);
    EXPECT_NE(script.find("1 0.03 \"fast dp=0.01\""), std::string::npos) << script;
    EXPECT_NE(script.find("8 0.004 \"slow dp=0.01\""), std::string::npos) << script;
    EXPECT_NE(script.find("with labels"), std::string::npos);
    // A quote in the title or the error's name is doubled, as gnuplot's single-quoted
    // strings need (the periodicWave case's "the flume's wave" ended its plot).
    const std::string quoted = frontScript(runs, "the flume's wave", "1 - kept", "w.png");
    EXPECT_NE(quoted.find("set title 'the flume''s wave'"), std::string::npos) << quoted;
}
