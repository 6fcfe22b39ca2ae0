#pragma once
// Run-time post-processing, as OpenFOAM's function objects: the `functions` dictionary of
// system/controlDict lists them, each selected by its `type`,
//   functions
//   {
//       energy { type phaseTotals; executeInterval 10; }
//   }
// execute() runs after every executeInterval-th step (default 1) and write() at each write
// time. A function object writes postProcessing/<name>/<startTime>/<file>.dat, a header
// naming the columns and their units, then one line per execution; a restarted run writes
// into the folder of its own start time, so no earlier record is touched.

#include "ISPH/case/Case.hpp"
#include "ISPH/core/Registry.hpp"
#include "ISPH/fields/ParticleFields.hpp"
#include "ISPH/particles/ParticleSet.hpp"
#include "ISPH/particles/Phases.hpp"
#include "ISPH/sph/Discretisation.hpp"

#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace ISPH
{

/// What a function object sees of the run after a step.
struct FlowState
{
    const ParticleSet& particles;
    const ParticleFields& fields;
    const Phases& phases;
    vector g;
    scalar time;
};

/// What a function object is built from.
struct FunctionObjectSetup
{
    const word& name;       // its keyword in `functions`
    const Dictionary& dict; // its sub-dictionary
    const Case& runCase;
    const Phases& phases;
    const Discretisation& discretisation;
    scalar startTime; // of this run: names the output folder
};

class FunctionObject
{
public:
    explicit FunctionObject(const FunctionObjectSetup& setup);
    virtual ~FunctionObject() = default;
    FunctionObject(const FunctionObject&) = delete;
    FunctionObject& operator=(const FunctionObject&) = delete;

    static std::unique_ptr<FunctionObject> New(const FunctionObjectSetup& setup);

    const word& name() const { return name_; }
    /// Steps between executions (executeInterval, >= 1).
    int executeInterval() const { return executeInterval_; }

    virtual void execute(const FlowState& state) = 0;
    /// At write times: flushes the open files.
    virtual void write();

protected:
    /// Replaces executeInterval (for a function object that reads its interval under another
    /// keyword). Throws FatalError for an interval < 1.
    void setExecuteInterval(int steps);

    /// Opens postProcessing/<name>/<startTime>/<fileName> (replacing a file of the same
    /// name) and writes the header: a comment line per entry of `header`.
    std::ofstream& openFile(const std::string& fileName, const std::vector<std::string>& header);

private:
    word name_;
    std::string directory_;
    int executeInterval_;
    std::vector<std::unique_ptr<std::ofstream>> files_;
};

using FunctionObjectRegistry = Registry<FunctionObject, const FunctionObjectSetup&>;

/// The function objects of a case, run by the time loop.
class FunctionObjectList
{
public:
    FunctionObjectList(const Case& runCase, const Phases& phases,
                       const Discretisation& discretisation, scalar startTime);

    /// After a step (the step's index counts from the start of the run).
    void execute(const FlowState& state, long stepIndex);
    void write();

    std::size_t size() const { return functions_.size(); }
    std::string names() const;

private:
    std::vector<std::unique_ptr<FunctionObject>> functions_;
};

} // namespace ISPH
