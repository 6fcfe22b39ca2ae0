// What bench/speedVsError and bench/stability share (bench/BenchSupport.hpp): their command
// line and the runs at once.

#include "BenchSupport.hpp"
#include "ISPH/core/Error.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <vector>

using namespace ISPH::bench;

namespace
{

BenchOptions parse(std::vector<std::string> words)
{
    words.insert(words.begin(), "bench");
    std::vector<char*> argv;
    for (std::string& word : words)
    {
        argv.push_back(word.data());
    }
    return parseBenchOptions(static_cast<int>(argv.size()), argv.data(), "bench [...]", {"--quick"},
                             {"--keep"});
}

} // namespace

TEST(BenchSupport, OptionsDefaultToEveryCaseOneJobOneThread)
{
    const BenchOptions options = parse({});
    EXPECT_TRUE(options.cases.empty());
    EXPECT_TRUE(options.selected("anything"));
    EXPECT_EQ(options.jobs, 1);
    EXPECT_EQ(options.threads, 1);
    EXPECT_FALSE(options.list);
    EXPECT_EQ(options.output, std::string(ISPH_SOURCE_DIR) + "/bench");
    EXPECT_TRUE(options.flags.empty());
    EXPECT_TRUE(options.values.empty());
}

TEST(BenchSupport, OptionsReadCasesCountsAndTheBenchmarksOwn)
{
    const BenchOptions options =
        parse({"--case", "a", "--jobs", "2", "--case", "b", "--threads", "0", "--keep", "/tmp/k",
               "--quick", "--output", "out", "--list"});
    EXPECT_EQ(options.cases, (std::vector<std::string>{"a", "b"}));
    EXPECT_TRUE(options.selected("b"));
    EXPECT_FALSE(options.selected("c"));
    EXPECT_EQ(options.jobs, 2);
    EXPECT_EQ(options.threads, 1); // at least one
    EXPECT_EQ(options.output, "out");
    EXPECT_TRUE(options.list);
    EXPECT_EQ(options.flags.count("--quick"), 1u);
    EXPECT_EQ(options.values.at("--keep"), "/tmp/k");
}

TEST(BenchSupport, UnknownArgumentOrMissingValueIsFatalWithTheUsage)
{
    try
    {
        parse({"--kep", "x"});
        FAIL() << "accepted --kep";
    }
    catch (const ISPH::FatalError& error)
    {
        EXPECT_NE(std::string(error.what()).find("usage: bench [...]"), std::string::npos);
    }
    EXPECT_THROW(parse({"--jobs"}), ISPH::FatalError);
    EXPECT_THROW(parse({"--keep"}), ISPH::FatalError);
}

TEST(BenchSupport, RunInParallelCallsEveryIndexOnce)
{
    std::vector<std::atomic<int>> calls(17);
    runInParallel(calls.size(), 3, [&](std::size_t i) { ++calls[i]; });
    for (const auto& count : calls)
    {
        EXPECT_EQ(count.load(), 1);
    }
}
