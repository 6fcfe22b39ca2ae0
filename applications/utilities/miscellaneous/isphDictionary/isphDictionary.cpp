// isphDictionary: prints or edits the entries of a dictionary file, like OpenFOAM's
// foamDictionary. The library does the work: ISPH/dictionary/DictionaryFile edits the text of one
// entry, and the Dictionary writer prints.

#include "ISPH/case/Arguments.hpp"
#include "ISPH/core/Error.hpp"
#include "ISPH/dictionary/DictionaryFile.hpp"

#include <filesystem>
#include <iostream>

namespace
{

namespace po = boost::program_options;

const char* const purpose =
    "Prints or edits the dictionary <file> (relative to -case).\n"
    "-entry names an entry by a dotted path: a.b.c is keyword c of sub-dictionary b of\n"
    "sub-dictionary a. Printed values have $macros expanded. -set, -add and -remove rewrite only\n"
    "that entry: the rest of the file, comments, $macros and #include lines stay as written.";

// What the command line asks for: "entry" (print it), or the one option of -value, -keywords,
// -set, -add, -remove and -expand that is given. All but -keywords and -expand need -entry.
std::string chosenAction(const ISPH::Arguments& args)
{
    std::string action = "entry";
    for (const char* option : {"value", "keywords", "set", "add", "remove", "expand"})
    {
        if (args.has(option))
        {
            if (action != "entry")
            {
                throw ISPH::FatalError("-" + action + " and -" + option + " exclude each other");
            }
            action = option;
        }
    }
    if (action == "expand" && args.has("entry"))
    {
        throw ISPH::FatalError("-expand prints the whole file; it takes no -entry");
    }
    if (action != "expand" && action != "keywords" && !args.has("entry"))
    {
        throw ISPH::FatalError(action == "entry"
                                   ? "nothing to do: give -entry, -keywords or -expand"
                                   : "-" + action + " needs -entry");
    }
    return action;
}

} // namespace

int main(int argc, char** argv)
{
    using namespace ISPH;
    po::options_description options("Dictionary");
    auto addOption = options.add_options();
    addOption("entry", po::value<std::string>(), "the entry to print or edit, as a dotted path");
    addOption("value", "print only the value of -entry");
    addOption("keywords", "list the keywords of the file, or of the -entry sub-dictionary");
    addOption("set", po::value<std::string>(), "replace the value of the existing -entry");
    addOption("add", po::value<std::string>(),
              "set -entry, creating it and its sub-dictionaries when absent");
    addOption("remove", "remove -entry");
    addOption("expand", "print the file with $macros and #include expanded (comments dropped)");
    const Arguments args(argc, argv, "isphDictionary", purpose, options, {"file"});
    try
    {
        const std::string action = chosenAction(args);
        const auto option = [&](const char* name)
        { return args.has(name) ? args.options()[name].as<std::string>() : std::string(); };
        const std::string entry = option("entry");
        DictionaryFile dictionary((std::filesystem::path(args.caseDir()) / args.positional("file"))
                                      .lexically_normal()
                                      .string());
        const Dictionary& top = dictionary.dictionary();
        if (action == "expand")
        {
            std::cout << top.toString(
                top.subDictOrEmpty("FoamFile").getOrDefault<word>("class", ""));
        }
        else if (action == "keywords")
        {
            const Entry* listed = args.has("entry") ? &top.lookupEntry(entry) : nullptr;
            if (listed && !listed->isDictionary())
            {
                throw FatalError(listed->file + ":" + std::to_string(listed->line) + ": keyword '" +
                                 listed->keyword + "' is not a sub-dictionary");
            }
            for (const std::string& keyword : (listed ? *listed->dictionary : top).toc())
            {
                std::cout << keyword << "\n";
            }
        }
        else if (action == "set" || action == "add" || action == "remove")
        {
            if (action == "set")
            {
                dictionary.set(entry, option("set"));
            }
            else if (action == "add")
            {
                dictionary.add(entry, option("add"));
            }
            else
            {
                dictionary.remove(entry);
            }
            dictionary.write();
        }
        else if (action == "value")
        {
            const Entry& found = top.lookupEntry(entry);
            std::cout << Dictionary::valueText(found) << (found.isDictionary() ? "" : "\n");
        }
        else
        {
            std::cout << Dictionary::entryText(top.lookupEntry(entry));
        }
    }
    catch (const std::exception& error)
    {
        printFatalError(error);
        return 1;
    }
    return 0;
}
