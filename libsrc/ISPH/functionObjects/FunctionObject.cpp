#include "ISPH/functionObjects/FunctionObject.hpp"

#include "ISPH/core/Error.hpp"

#include <filesystem>

namespace ISPH
{

FunctionObject::FunctionObject(const FunctionObjectSetup& setup)
    : name_(setup.name), directory_(setup.runCase.path("postProcessing/" + setup.name + "/" +
                                                       setup.runCase.timeName(setup.startTime))),
      executeInterval_(setup.dict.getOrDefault<int>("executeInterval", 1))
{
    if (executeInterval_ < 1)
    {
        setup.dict.error("executeInterval", "must be at least 1 (steps between executions)");
    }
}

std::unique_ptr<FunctionObject> FunctionObject::New(const FunctionObjectSetup& setup)
{
    const word type = setup.dict.get<word>("type");
    const Entry* entry = setup.dict.findEntry("type");
    return FunctionObjectRegistry::create(
        type, entry->file + ":" + std::to_string(entry->line) + ": keyword 'type'", setup);
}

void FunctionObject::setExecuteInterval(int steps)
{
    if (steps < 1)
    {
        throw FatalError("function object '" + name_ + "': the interval must be at least 1 step");
    }
    executeInterval_ = steps;
}

void FunctionObject::write()
{
    for (auto& file : files_)
    {
        file->flush();
    }
}

std::ofstream& FunctionObject::openFile(const std::string& fileName,
                                        const std::vector<std::string>& header)
{
    std::filesystem::create_directories(directory_);
    const std::string path = directory_ + "/" + fileName;
    auto file = std::make_unique<std::ofstream>(path, std::ios::trunc);
    if (!*file)
    {
        throw FatalError(path + ": cannot be written (function object '" + name_ + "')");
    }
    file->precision(10);
    for (const std::string& line : header)
    {
        *file << "# " << line << "\n";
    }
    files_.push_back(std::move(file));
    return *files_.back();
}

FunctionObjectList::FunctionObjectList(const Case& runCase, const Phases& phases,
                                       const Discretisation& discretisation, scalar startTime)
{
    const Dictionary& functions = runCase.controlDict().subDictOrEmpty("functions");
    for (const std::string& name : functions.toc())
    {
        if (!functions.isDict(name))
        {
            functions.error(name,
                            "expected a function object, e.g. " + name + " { type phaseTotals; }");
        }
        functions_.push_back(FunctionObject::New(
            {name, functions.subDict(name), runCase, phases, discretisation, startTime}));
    }
}

void FunctionObjectList::execute(const FlowState& state, long stepIndex)
{
    for (auto& function : functions_)
    {
        if (stepIndex % function->executeInterval() == 0)
        {
            function->execute(state);
        }
    }
}

void FunctionObjectList::write()
{
    for (auto& function : functions_)
    {
        function->write();
    }
}

std::string FunctionObjectList::names() const
{
    std::string list;
    for (const auto& function : functions_)
    {
        list += (list.empty() ? "" : ", ") + function->name();
    }
    return list.empty() ? "none" : list;
}

} // namespace ISPH
