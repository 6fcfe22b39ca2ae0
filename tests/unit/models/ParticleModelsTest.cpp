// ParticleModels: the models a case declares are built by name, called at their hook points
// in the order the case lists them, and timed under their own names; a case that declares
// none has none (and the wall guard comes with walls only).

#include "ISPH/models/ParticleModels.hpp"
#include "ISPH/case/RunReport.hpp"
#include "ISPH/core/Error.hpp"
#include "ISPH/dictionary/Dictionary.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

using namespace ISPH;

namespace
{

/// Records the hooks it is called at, and adds `value` to ax at addAcceleration.
class RecordingModel final : public ParticleModel
{
public:
    RecordingModel(const word& type, scalar value, std::vector<std::string>& calls)
        : ParticleModel(type, addAccelerationHook | correctVelocityHook), value_(value),
          calls_(calls)
    {
    }
    void addAcceleration(StepContext&, std::vector<scalar>& ax, std::vector<scalar>&) override
    {
        calls_.push_back(type() + ":addAcceleration");
        for (scalar& a : ax)
        {
            a += value_;
        }
    }
    void correctVelocity(StepContext&) override { calls_.push_back(type() + ":correctVelocity"); }

private:
    scalar value_;
    std::vector<std::string>& calls_;
};

std::vector<std::string> calls;

const bool registeredFirst =
    ParticleModelRegistry::add("recordFirst",
                               [](const ModelSetup& setup) -> std::unique_ptr<ParticleModel>
                               {
                                   return std::make_unique<RecordingModel>(
                                       "recordFirst", setup.dict.get<scalar>("value"), calls);
                               });
const bool registeredSecond =
    ParticleModelRegistry::add("recordSecond",
                               [](const ModelSetup& setup) -> std::unique_ptr<ParticleModel>
                               {
                                   return std::make_unique<RecordingModel>(
                                       "recordSecond", setup.dict.get<scalar>("value"), calls);
                               });

struct Fixture
{
    Dictionary kernel = Dictionary::readString("type hybrid;", "system/isphSchemes/kernel");
    Discretisation discretisation{kernel, 0.01};
    Domain domain{0.01, {0, 0}, {1, 1}, false, false};
    ParticleSet particles;
    std::ostringstream log;
    RunReport report{log, 0, 1, 1e9};

    Fixture()
    {
        particles.push(0.5, 0.5, ParticleKind::fluid, 0, 1, 1000);
        particles.push(0.6, 0.5, ParticleKind::fluid, 0, 1, 1000);
    }
};

} // namespace

TEST(ParticleModels, CalledAtTheirHooksInTheCasesOrder)
{
    Fixture setup;
    const Dictionary solution =
        Dictionary::readString("corrections { recordSecond { value 2; } recordFirst { value 1; } }",
                               "system/isphSolution");
    ParticleModels models(solution, setup.discretisation, setup.domain, setup.particles,
                          setup.report);
    EXPECT_EQ(models.names(), "recordSecond, recordFirst"); // no walls: no wall guard

    NeighbourList list(setup.domain, setup.discretisation.table());
    list.build(setup.particles);
    ParticleFields fields;
    fields.resize(setup.particles.size());
    StepContext step{list, setup.particles, fields, 0.0, 1e-3};
    std::vector<scalar> ax(2, 0.0), az(2, 0.0);
    calls.clear();
    models.correctProperties(step); // neither works here
    models.addAcceleration(step, ax, az);
    models.correctVelocity(step);
    models.constrainPositions(step);
    const std::vector<std::string> expected{
        "recordSecond:addAcceleration", "recordFirst:addAcceleration",
        "recordSecond:correctVelocity", "recordFirst:correctVelocity"};
    EXPECT_EQ(calls, expected);
    EXPECT_DOUBLE_EQ(ax[0], 3.0); // both accelerations added
    EXPECT_DOUBLE_EQ(az[0], 0.0);

    setup.report.summary(2);
    EXPECT_NE(setup.log.str().find("recordSecond"), std::string::npos) << setup.log.str();
    EXPECT_NE(setup.log.str().find("recordFirst"), std::string::npos) << setup.log.str();
}

TEST(ParticleModels, NoneDeclaredNoneBuiltAndWallsBringTheWallGuard)
{
    Fixture setup;
    const Dictionary empty = Dictionary::readString("reorderInterval 20;", "system/isphSolution");
    EXPECT_EQ(
        ParticleModels(empty, setup.discretisation, setup.domain, setup.particles, setup.report)
            .size(),
        0u);
    setup.particles.push(0.5, 0.0, ParticleKind::wall, 0, 1, 1000);
    ParticleModels withWalls(empty, setup.discretisation, setup.domain, setup.particles,
                             setup.report);
    EXPECT_EQ(withWalls.names(), "wallGuard");
}

TEST(ParticleModels, UnknownModelNamesFileLineAndTheValidTypes)
{
    Fixture setup;
    const Dictionary solution = Dictionary::readString(
        "corrections\n{\n    XSPh { coefficient 0.1; }\n}\n", "system/isphSolution");
    try
    {
        ParticleModels models(solution, setup.discretisation, setup.domain, setup.particles,
                              setup.report);
        FAIL() << "an unknown model type was accepted";
    }
    catch (const FatalError& error)
    {
        const std::string message = error.what();
        EXPECT_NE(message.find("system/isphSolution:3"), std::string::npos) << message;
        EXPECT_NE(message.find("XSPh"), std::string::npos) << message;
        EXPECT_NE(message.find("XSPH"), std::string::npos) << message; // the valid types
    }
}
