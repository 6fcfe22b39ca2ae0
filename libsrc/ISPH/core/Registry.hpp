#pragma once
// Run-time selection by name, as OpenFOAM's: a model registers a factory under its type name
// (static registration in its .cpp file) and is created from the word a dictionary gives.

#include "ISPH/core/Error.hpp"

#include <functional>
#include <map>
#include <memory>
#include <string>

namespace ISPH
{

template <class Base, class... Args> class Registry
{
public:
    using Factory = std::function<std::unique_ptr<Base>(Args...)>;

    /// Registers `factory` under `name`; returns true so it can initialise a static.
    static bool add(const std::string& name, Factory factory)
    {
        table()[name] = std::move(factory);
        return true;
    }

    static bool has(const std::string& name) { return table().count(name) > 0; }

    /// The registered names, sorted, separated by spaces (for error messages).
    static std::string names()
    {
        std::string list;
        for (const auto& item : table())
        {
            list += (list.empty() ? "" : " ") + item.first;
        }
        return list;
    }

    /// Creates the model `name`; `context` prefixes the error (e.g. "system/isphSchemes:4:
    /// keyword 'type'") when the name is unknown.
    static std::unique_ptr<Base> create(const std::string& name, const std::string& context,
                                        Args... args)
    {
        auto found = table().find(name);
        if (found == table().end())
        {
            throw FatalError(context + ": unknown type '" + name +
                             "'; valid types are: " + names());
        }
        return found->second(std::forward<Args>(args)...);
    }

private:
    static std::map<std::string, Factory>& table()
    {
        static std::map<std::string, Factory> registered;
        return registered;
    }
};

} // namespace ISPH
