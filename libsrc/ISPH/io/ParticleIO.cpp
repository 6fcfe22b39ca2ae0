#include "ISPH/io/ParticleIO.hpp"

#include "ISPH/case/TimeFolders.hpp"
#include "ISPH/core/Error.hpp"
#include "ISPH/io/AtomicFile.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkLogger.h>
#include <vtkLongLongArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <regex>
#include <set>
#include <sstream>

namespace ISPH
{

namespace
{

vtkSmartPointer<vtkDoubleArray> scalarArray(const char* name, const std::vector<scalar>& values)
{
    auto array = vtkSmartPointer<vtkDoubleArray>::New();
    array->SetName(name);
    array->SetNumberOfComponents(1);
    array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    std::copy(values.begin(), values.end(), array->GetPointer(0));
    return array;
}

vtkSmartPointer<vtkDoubleArray> vectorArray(const char* name, const std::vector<scalar>& a,
                                            const std::vector<scalar>& b)
{
    auto array = vtkSmartPointer<vtkDoubleArray>::New();
    array->SetName(name);
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(static_cast<vtkIdType>(a.size()));
    double* data = array->GetPointer(0);
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        data[3 * i] = a[i];
        data[3 * i + 1] = 0.0;
        data[3 * i + 2] = b[i];
    }
    return array;
}

/// The point-data array `name`, or nullptr when the file has none.
/// Checks that it has `components` components and one tuple per point.
vtkDataArray* optionalArray(vtkPolyData* poly, const char* name, int components,
                            const std::string& path)
{
    vtkDataArray* array = poly->GetPointData()->GetArray(name);
    if (array && array->GetNumberOfComponents() != components)
    {
        throw FatalError(path + ": array '" + name + "' has " +
                         std::to_string(array->GetNumberOfComponents()) + " components, expected " +
                         std::to_string(components));
    }
    if (array && array->GetNumberOfTuples() != poly->GetNumberOfPoints())
    {
        throw FatalError(path + ": array '" + name + "' has " +
                         std::to_string(array->GetNumberOfTuples()) + " values for " +
                         std::to_string(poly->GetNumberOfPoints()) + " particles");
    }
    return array;
}

vtkDataArray* requireArray(vtkPolyData* poly, const char* name, int components,
                           const std::string& path)
{
    vtkDataArray* array = optionalArray(poly, name, components, path);
    if (!array)
    {
        throw FatalError(path + ": particle file has no array '" + name + "'");
    }
    return array;
}

/// A number as the messages write it (3, 0.5, nan, 1e+300).
std::string numberText(double value)
{
    std::ostringstream out;
    out << value;
    return out.str();
}

/// Value i of the one-component array `array` as an integer in [low, high]. A value that is
/// not finite, not whole or outside the range is refused before any conversion (a cast of such
/// a double to an integer type is undefined), naming the file, the array and the particle.
long long integerValue(vtkDataArray* array, vtkIdType i, long long low, long long high,
                       const std::string& path)
{
    const double value = array->GetComponent(i, 0);
    if (!(value >= static_cast<double>(low) && value <= static_cast<double>(high)) ||
        value != std::floor(value))
    {
        throw FatalError(path + ": particle " + std::to_string(i) + " has " + array->GetName() +
                         " " + numberText(value) + " (expected an integer from " +
                         std::to_string(low) + " to " + std::to_string(high) + ")");
    }
    return static_cast<long long>(value);
}

/// The field-data string array patchNames; empty for files written before patches existed.
std::vector<std::string> readPatchNames(vtkFieldData* fieldData, const std::string& path)
{
    vtkAbstractArray* stored = fieldData->GetAbstractArray("patchNames");
    if (!stored)
    {
        return {};
    }
    auto* strings = vtkStringArray::SafeDownCast(stored);
    if (!strings)
    {
        throw FatalError(path + ": field data 'patchNames' is not a string array");
    }
    std::vector<std::string> names;
    for (vtkIdType i = 0; i < strings->GetNumberOfValues(); ++i)
    {
        names.push_back(strings->GetValue(i));
    }
    return names;
}

/// VTK's output window while a VtkMessages lives: it hands the errors of objects that nobody
/// watches (VTK's internal parser and compressor) to it and drops the rest, instead of
/// printing them.
class CapturingOutputWindow : public vtkOutputWindow
{
public:
    static CapturingOutputWindow* New();
    void DisplayErrorText(const char* text) override
    {
        if (sink && text)
        {
            sink(text);
        }
    }
    void DisplayText(const char*) override {}
    std::function<void(const char*)> sink;
};
vtkStandardNewMacro(CapturingOutputWindow);

/// Collects VTK's errors of one read or write instead of letting VTK print them (its output
/// window writes several coloured lines per problem); the first one becomes part of the
/// suite's one-line message. Its warnings are dropped (they do not fail a read). The objects of the
/// read or write are watched (VTK prints nothing for an object with an observer of its errors), and
/// VTK's output window is replaced while it lives for those that cannot be.
/// The output window and the logger's verbosity are global to the process, so one VtkMessages
/// lives at a time: the reads and writes of particle files are serialised. Two at once (the
/// benchmarks read time folders from several threads) swapped the window under each other and
/// could leave one whose VtkMessages was gone installed: speedVsError --jobs 2 died of heap
/// corruption after 66 runs.
class VtkMessages
{
public:
    VtkMessages()
        : lock_(globalsMutex()), previous_(vtkOutputWindow::GetInstance()),
          verbosity_(vtkLogger::GetCurrentVerbosityCutoff())
    {
        // VTK's logger prints the errors on stderr besides the output window.
        vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
        command_->SetClientData(this);
        command_->SetCallback(
            [](vtkObject*, unsigned long, void* self, void* text)
            { static_cast<VtkMessages*>(self)->add(static_cast<const char*>(text)); });
        window_->sink = [this](const char* text) { add(text); };
        vtkOutputWindow::SetInstance(window_);
    }
    ~VtkMessages()
    {
        vtkOutputWindow::SetInstance(previous_);
        vtkLogger::SetStderrVerbosity(verbosity_);
    }
    VtkMessages(const VtkMessages&) = delete;
    VtkMessages& operator=(const VtkMessages&) = delete;

    /// Sends the errors of `object` here and silences its warnings.
    void watch(vtkObject* object)
    {
        if (object)
        {
            object->AddObserver(vtkCommand::ErrorEvent, command_);
            object->AddObserver(vtkCommand::WarningEvent, ignore_);
        }
    }
    vtkCommand* command() { return command_; }
    bool empty() const { return first_.empty(); }
    /// "VTK: <the first message>", or "" when there was none.
    std::string text() const { return first_.empty() ? "" : "VTK: " + first_; }

private:
    void add(const char* text)
    {
        if (first_.empty() && text)
        {
            first_ = shorten(text);
        }
    }

    /// VTK's "ERROR: In <source>, line N\n<class> (0x...): <message>\n\n" as "<message>".
    static std::string shorten(std::string text)
    {
        if (text.rfind("ERROR: In ", 0) == 0 || text.rfind("Warning: In ", 0) == 0)
        {
            const auto end = text.find('\n');
            text = end == std::string::npos ? text : text.substr(end + 1);
        }
        const auto object = text.find("): ");
        if (object != std::string::npos && object < 80)
        {
            text = text.substr(object + 3);
        }
        while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
        {
            text.pop_back();
        }
        for (char& c : text)
        {
            c = c == '\n' ? ' ' : c;
        }
        return text;
    }

    static std::recursive_mutex& globalsMutex()
    {
        static std::recursive_mutex mutex;
        return mutex;
    }

    std::lock_guard<std::recursive_mutex> lock_; // first: held until the globals are restored
    vtkSmartPointer<vtkOutputWindow> previous_;
    vtkLogger::Verbosity verbosity_;
    vtkNew<CapturingOutputWindow> window_;
    std::string first_;
    vtkNew<vtkCallbackCommand> command_;
    vtkNew<vtkCallbackCommand> ignore_; // no callback: the event is taken and dropped
};

/// The line (from 1) of position `at` of the file's text.
long lineOf(const std::string& text, std::size_t at)
{
    return 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
}

/// Checks the type attribute of every <DataArray> and <Array> element of the XML part (up to
/// <AppendedData>) before VTK reads the file: VTK's XML reader dereferences a null array for
/// a FieldData array whose type is missing or unknown (type="Mloat64", or no type attribute:
/// a segmentation fault in vtkXMLReader::ReadXMLInformation, found by fuzz/fuzzParticleFile).
/// It takes every element nested in <FieldData>, <PointData> or <CellData> for an array,
/// whatever its name, so an element there other than DataArray or Array is refused too
/// (<DataArryya tpe="Int64" ...> in FieldData crashed it the same way, found by the fuzzer in
/// session 13).
void checkArrayTypes(const std::string& path)
{
    static const std::set<std::string> known{"Int8",    "UInt8",   "Int16",  "UInt16",
                                             "Int32",   "UInt32",  "Int64",  "UInt64",
                                             "Float32", "Float64", "String", "Bit"};
    std::ifstream in(path, std::ios::binary);
    std::string xml;
    char buffer[65536];
    while (in.read(buffer, sizeof buffer).gcount() > 0)
    {
        xml.append(buffer, static_cast<std::size_t>(in.gcount()));
        const std::size_t appended = xml.find("<AppendedData");
        if (appended != std::string::npos)
        {
            xml.resize(appended);
            break;
        }
    }
    const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    // No std::regex: its recursion overflows the stack on a long tag.
    for (const std::string opening : {"<DataArray", "<Array"})
    {
        for (std::size_t at = xml.find(opening); at != std::string::npos;
             at = xml.find(opening, at + 1))
        {
            const std::size_t start = at + opening.size();
            if (start < xml.size() && !space(xml[start]) && xml[start] != '/' && xml[start] != '>')
            {
                continue; // another element, e.g. <DataArrayX
            }
            const std::size_t end = std::min(xml.find('>', start), xml.size());
            std::string name;
            bool typed = false;
            for (std::size_t a = xml.find("type", start); a < end; a = xml.find("type", a + 1))
            {
                std::size_t v = a + 4;
                while (v < end && space(xml[v]))
                {
                    ++v;
                }
                if (!space(xml[a - 1]) || v >= end || xml[v] != '=')
                {
                    continue; // e.g. header_type, or "type" inside a value
                }
                ++v;
                while (v < end && space(xml[v]))
                {
                    ++v;
                }
                if (v < end && (xml[v] == '"' || xml[v] == '\''))
                {
                    const std::size_t close = xml.find(xml[v], v + 1);
                    if (close < end)
                    {
                        name = xml.substr(v + 1, close - v - 1);
                        typed = true;
                    }
                }
                break;
            }
            if (!typed || !known.count(name))
            {
                throw FatalError(path + ":" + std::to_string(lineOf(xml, at)) +
                                 ": truncated or corrupted: " +
                                 (typed ? "unknown array type '" + name + "'"
                                        : std::string("an array without a type")));
            }
        }
    }
    const auto nameAt = [&](std::size_t start)
    {
        std::size_t stop = start;
        while (stop < xml.size() && !space(xml[stop]) && xml[stop] != '/' && xml[stop] != '>')
        {
            ++stop;
        }
        return xml.substr(start, stop - start);
    };
    for (const std::string container : {"FieldData", "PointData", "CellData"})
    {
        const std::string opening = "<" + container;
        for (std::size_t at = xml.find(opening); at != std::string::npos;
             at = xml.find(opening, at + 1))
        {
            const std::size_t tagEnd = xml.find('>', at);
            if (nameAt(at + 1) != container || tagEnd == std::string::npos ||
                xml[tagEnd - 1] == '/')
            {
                continue; // another element, or an empty <FieldData/>
            }
            const std::size_t close = std::min(xml.find("</" + container, tagEnd), xml.size());
            // The direct children; an array's own content (VTK's <InformationKey> elements,
            // inline values) is skipped to its closing tag.
            for (std::size_t child = xml.find('<', tagEnd); child < close;
                 child = xml.find('<', child + 1))
            {
                const char next = child + 1 < xml.size() ? xml[child + 1] : '/';
                if (next == '/' || next == '!' || next == '?')
                {
                    continue; // a closing tag, a comment
                }
                const std::string element = nameAt(child + 1);
                if (element != "DataArray" && element != "Array")
                {
                    throw FatalError(path + ":" + std::to_string(lineOf(xml, child)) +
                                     ": truncated or corrupted: an element <" + element +
                                     "> inside <" + container +
                                     ">, where only DataArray and Array elements belong");
                }
                const std::size_t end = xml.find('>', child);
                if (end != std::string::npos && xml[end - 1] != '/')
                {
                    child = std::min(xml.find("</" + element, end), close);
                }
            }
        }
    }
}

/// The bytes of base64 text (whitespace skipped), decoded group by group, so that the
/// separately encoded header and data of a compressed inline array (each with its own padding)
/// decode as one. Stops at the first character that is not base64.
std::string decodeBase64(const std::string& text, std::size_t begin, std::size_t end)
{
    const auto value = [](char c) -> int
    {
        if (c >= 'A' && c <= 'Z')
            return c - 'A';
        if (c >= 'a' && c <= 'z')
            return c - 'a' + 26;
        if (c >= '0' && c <= '9')
            return c - '0' + 52;
        if (c == '+')
            return 62;
        if (c == '/')
            return 63;
        return c == '=' ? -2 : -1;
    };
    std::string bytes;
    int group[4];
    int filled = 0;
    for (std::size_t at = begin; at < end; ++at)
    {
        const char c = text[at];
        if (c == ' ' || c == '\n' || c == '\r' || c == '\t')
        {
            continue;
        }
        const int v = value(c);
        if (v == -1)
        {
            break;
        }
        group[filled++] = v;
        if (filled < 4)
        {
            continue;
        }
        filled = 0;
        if (group[0] < 0 || group[1] < 0)
        {
            break;
        }
        bytes.push_back(static_cast<char>((group[0] << 2) | (group[1] >> 4)));
        if (group[2] >= 0)
        {
            bytes.push_back(static_cast<char>(((group[1] & 15) << 4) | (group[2] >> 2)));
            if (group[3] >= 0)
            {
                bytes.push_back(static_cast<char>(((group[2] & 3) << 6) | group[3]));
            }
        }
    }
    return bytes;
}

/// Checks the binary data of a VTK XML file against the file before VTK reads it, for both
/// layouts: appended raw bytes (what the suite wrote before it wrote inline base64; VTK's own
/// default) and inline base64 (format="binary", what writeParticles writes). VTK trusts the
/// block counts and sizes in the data headers: a corrupted count makes it allocate without
/// bound (the run hangs or exhausts the memory instead of stopping with an error), and a
/// truncated file is read past its end. Appended base64 data is left to VTK.
void checkBinaryData(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    const auto fileSize = static_cast<std::uint64_t>(std::filesystem::file_size(path));
    // The XML part: up to the '_' that starts appended data, or the whole file.
    std::string head;
    std::size_t marker = std::string::npos;
    std::size_t appended = std::string::npos;
    char buffer[65536];
    while (in.read(buffer, sizeof buffer).gcount() > 0)
    {
        head.append(buffer, static_cast<std::size_t>(in.gcount()));
        appended = head.find("<AppendedData");
        marker = appended == std::string::npos ? marker : head.find('_', appended);
        if (marker != std::string::npos)
        {
            break;
        }
    }
    // The data begin at the '_' right after the <AppendedData ...> tag. VTK scans on to the
    // first '_' it meets; without one there it takes its block headers from elsewhere (an
    // allocation of 7.8 GB, found by fuzzParticleFile after 688 367 executions).
    if (appended != std::string::npos)
    {
        const std::size_t tagEnd = head.find('>', appended);
        const std::size_t first = tagEnd == std::string::npos
                                      ? std::string::npos
                                      : head.find_first_not_of(" \t\r\n", tagEnd + 1);
        if (marker == std::string::npos || first != marker)
        {
            throw FatalError(path + ":" + std::to_string(lineOf(head, appended)) +
                             ": truncated or corrupted: the <AppendedData> element does not "
                             "start with the '_' that marks the start of its data");
        }
    }
    const bool raw =
        appended != std::string::npos &&
        head.substr(appended, marker - appended).find("encoding=\"raw\"") != std::string::npos;
    const std::string xml = appended == std::string::npos ? head : head.substr(0, appended);
    const std::uint64_t start = raw ? marker + 1 : 0;
    std::smatch match;
    const std::uint64_t headerSize =
        std::regex_search(xml, match, std::regex("header_type=\"UInt64\"")) ? 8 : 4;
    const bool compressed = xml.find("compressor=\"") != std::string::npos;
    in.clear();

    const auto corrupted = [&](const std::string& array, const std::string& what)
    { throw FatalError(path + ": truncated or corrupted: array '" + array + "' " + what); };
    // A count, offset or number of components of the XML (digits only, by the regexes); one
    // beyond 64 bits is refused (std::stoull would throw out_of_range; found by
    // fuzzParticleFile).
    const auto number = [&](const std::string& digits, const std::string& what)
    {
        if (digits.size() > 19)
        {
            throw FatalError(path + ": " + what + " " + digits.substr(0, 24) +
                             (digits.size() > 24 ? "..." : "") + " is out of range");
        }
        return static_cast<std::uint64_t>(std::stoull(digits));
    };
    // An array's data: the file from `start` (raw appended) or its decoded inline text.
    std::string inlineBytes;
    std::uint64_t size = fileSize;
    const auto readHeader = [&](const std::string& array, std::uint64_t position)
    {
        if (position + headerSize > size)
        {
            corrupted(array, "has its data past the end of the " +
                                 (raw ? "file (" + std::to_string(size) + " bytes)"
                                      : "array (" + std::to_string(size) + " bytes)"));
        }
        std::uint64_t value = 0;
        if (raw)
        {
            in.seekg(static_cast<std::streamoff>(position));
            in.read(reinterpret_cast<char*>(&value), static_cast<std::streamsize>(headerSize));
        }
        else
        {
            std::memcpy(&value, inlineBytes.data() + position, headerSize);
        }
        return value;
    };

    // Each array's size must be what the counts of its piece make it (VTK allocates by the
    // counts): NumberOfPoints tuples for point data and points, NumberOfVerts (and so on) for
    // a cell array's offsets; no count may exceed the bytes the file's data can hold.
    const std::regex element("<(/?)(DataArray|Array|PointData|CellData|Points|Verts|Lines|"
                             "Strips|Polys|Piece)\\b([^>]*)>");
    const std::regex nameAttribute("\\bName=\"([^\"]*)\"");
    const std::regex offsetAttribute("\\boffset=\"\\s*([0-9]+)\\s*\"");
    const std::regex anyOffsetAttribute("\\boffset=\"([^\"]*)\"");
    const std::regex wholeNumber("\\s*[0-9]+\\s*");
    const std::regex binaryAttribute("\\bformat=\"binary\"");
    const std::regex typeAttribute("\\btype=\"([A-Za-z0-9]+)\"");
    const std::regex componentsAttribute("\\bNumberOfComponents=\"\\s*([0-9]+)\\s*\"");
    const std::regex countAttribute(
        "\\bNumberOf(Points|Verts|Lines|Strips|Polys)=\"\\s*([0-9]+)\\s*\"");
    std::map<std::string, std::uint64_t> counts; // of the current piece
    // The appended arrays' blocks so far: where each starts, where it ends and whose it is.
    struct Block
    {
        std::uint64_t end;
        std::string name;
    };
    std::map<std::uint64_t, Block> blocks;
    std::string section;
    std::uint64_t total = 0; // uncompressed bytes of all arrays
    bool allBinary = true;   // no array in ASCII (or appended base64), which `total` misses
    // Tag by tag (a regex search over the whole file would scan the inline base64 text too).
    for (std::size_t at = xml.find('<'); at != std::string::npos; at = xml.find('<', at + 1))
    {
        const std::size_t tagEnd = std::min(xml.find('>', at), xml.size() - 1);
        std::smatch it;
        const std::string candidate = xml.substr(at, tagEnd + 1 - at);
        if (!std::regex_match(candidate, it, element))
        {
            continue;
        }
        const bool closing = it[1] == "/";
        const std::string tag = it[2];
        const std::string attributes = it[3];
        if (tag == "Piece" && !closing)
        {
            counts.clear();
            for (auto count =
                     std::sregex_iterator(attributes.begin(), attributes.end(), countAttribute);
                 count != std::sregex_iterator(); ++count)
            {
                counts[(*count)[1]] = number((*count)[2], "NumberOf" + (*count)[1].str());
            }
            continue;
        }
        if (tag != "DataArray" && tag != "Array")
        {
            section = closing ? "" : tag;
            continue;
        }
        if (closing)
        {
            continue;
        }
        // VTK 9.1 reads a points array of other than 3 components into a float array and
        // leaks it (found by fuzzParticleFile).
        if (section == "Points" &&
            (!std::regex_search(attributes, match, componentsAttribute) || match[1] != "3"))
        {
            throw FatalError(path + ":" + std::to_string(lineOf(xml, at)) +
                             ": the Points array needs NumberOfComponents=\"3\"");
        }
        // An offset that is not a whole number ("1S0") VTK reads as its leading digits, the
        // middle of another array's block (SEGV in vtkXMLDataParser::ReadBlock, found by
        // fuzzParticleFile after 261 481 executions).
        if (std::regex_search(attributes, match, anyOffsetAttribute) &&
            !std::regex_match(match[1].str(), wholeNumber))
        {
            const std::string offset = match[1].str().substr(0, 24);
            const std::string name =
                std::regex_search(attributes, match, nameAttribute) ? match[1].str() : "?";
            throw FatalError(path + ":" + std::to_string(lineOf(xml, at)) +
                             ": truncated or corrupted: the offset \"" + offset + "\" of array '" +
                             name + "' is not a whole number");
        }
        std::uint64_t position = 0;
        if (raw && std::regex_search(attributes, match, offsetAttribute))
        {
            position = start + number(match[1], "the offset of an array");
        }
        else if (std::regex_search(attributes, match, binaryAttribute))
        {
            const std::size_t text = tagEnd + 1;
            inlineBytes = decodeBase64(xml, text, std::min(xml.find('<', text), xml.size()));
            size = inlineBytes.size();
        }
        else
        {
            allBinary = false;
            continue;
        }
        const std::string name =
            std::regex_search(attributes, match, nameAttribute) ? match[1].str() : "?";
        std::uint64_t bytes = 0;  // uncompressed
        std::uint64_t extent = 0; // where the array's data ends, its header included
        if (compressed)
        {
            const std::uint64_t blocks = readHeader(name, position);
            const std::uint64_t blockSize = readHeader(name, position + headerSize);
            const std::uint64_t lastSize = readHeader(name, position + 2 * headerSize);
            if (blocks > size / headerSize || blockSize > (1u << 30) || lastSize > blockSize)
            {
                corrupted(name, "has a compression header that does not fit the file (" +
                                    std::to_string(blocks) + " blocks of " +
                                    std::to_string(blockSize) + " bytes)");
            }
            std::uint64_t stored = 0;
            for (std::uint64_t block = 0; block < blocks; ++block)
            {
                stored += readHeader(name, position + (3 + block) * headerSize);
                if (stored > size)
                {
                    break;
                }
            }
            extent = position + (3 + blocks) * headerSize + stored;
            if (extent > size)
            {
                corrupted(name, "has its data past the end of the " +
                                    std::string(raw ? "file (" : "array (") + std::to_string(size) +
                                    " bytes)");
            }
            bytes = blocks == 0 ? 0 : (blocks - 1) * blockSize + (lastSize ? lastSize : blockSize);
            // zlib expands a block by at most about 1032 times.
            if (bytes > 1100 * (stored + 64))
            {
                corrupted(name, "claims " + std::to_string(bytes) + " bytes from " +
                                    std::to_string(stored) + " compressed");
            }
        }
        else
        {
            bytes = readHeader(name, position);
            extent = position + headerSize + bytes;
            if (extent > size)
            {
                corrupted(name, "has its data past the end of the " +
                                    std::string(raw ? "file (" : "array (") + std::to_string(size) +
                                    " bytes)");
            }
        }
        // Each array has its own block: VTK 9.1 reading a String array from another
        // array's (Int64) block crashed (SEGV in vtkXMLReader::ReadArrayValues, found by
        // fuzzParticleFile); an offset into the middle of another block is refused as well.
        if (raw)
        {
            const auto next = blocks.lower_bound(position);
            const auto overlapped =
                next != blocks.end() && next->first < extent
                    ? next
                    : (next != blocks.begin() && std::prev(next)->second.end > position
                           ? std::prev(next)
                           : blocks.end());
            if (overlapped != blocks.end())
            {
                throw FatalError(path + ":" + std::to_string(lineOf(xml, at)) +
                                 ": truncated or corrupted: the appended data of array '" + name +
                                 "' (offset " + std::to_string(position - start) + ", " +
                                 std::to_string(extent - position) +
                                 " bytes) overlap those of "
                                 "array '" +
                                 overlapped->second.name + "' (offset " +
                                 std::to_string(overlapped->first - start) + ")");
            }
            blocks.emplace(position, Block{extent, name});
        }
        total += bytes;
        const std::string type =
            std::regex_search(attributes, match, typeAttribute) ? match[1].str() : "";
        static const std::map<std::string, std::uint64_t> widths{
            {"Float64", 8}, {"Float32", 4}, {"Int64", 8},  {"UInt64", 8}, {"Int32", 4},
            {"UInt32", 4},  {"Int16", 2},   {"UInt16", 2}, {"Int8", 1},   {"UInt8", 1}};
        const auto width = widths.find(type);
        const std::uint64_t components = std::regex_search(attributes, match, componentsAttribute)
                                             ? number(match[1], "NumberOfComponents")
                                             : 1;
        std::string count;
        if (section == "PointData" || section == "Points")
        {
            count = "Points";
        }
        else if ((section == "Verts" || section == "Lines" || section == "Strips" ||
                  section == "Polys") &&
                 name == "offsets")
        {
            count = section;
        }
        if (width != widths.end() && !count.empty() && counts.count(count))
        {
            const std::uint64_t tuples = counts.at(count);
            // (the product is formed only when it cannot overflow)
            if ((tuples > 0 && (components > bytes || tuples > bytes)) ||
                bytes != tuples * components * width->second)
            {
                corrupted(name, "holds " + std::to_string(bytes) + " bytes, not the " +
                                    std::to_string(components) + " x " + std::to_string(tuples) +
                                    " values of NumberOfComponents and NumberOf" + count);
            }
        }
    }
    for (const auto& [name, count] : counts)
    {
        if (allBinary && count > total)
        {
            throw FatalError(path + ": truncated or corrupted: NumberOf" + name + " " +
                             std::to_string(count) + " is more than the file's data can hold");
        }
    }
}

} // namespace

void writeParticles(const std::string& path, const ParticleSet& particles, scalar time,
                    const std::vector<OutputField>& extra, long timeIndex,
                    ParticleFileEncoding encoding)
{
    const auto n = static_cast<vtkIdType>(particles.size());
    vtkNew<vtkPolyData> poly;

    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
        points->SetPoint(i, particles.x[i], 0.0, particles.z[i]);
    }
    poly->SetPoints(points);

    // One vertex cell per particle so that ParaView renders the points as they are.
    vtkNew<vtkCellArray> vertices;
    vertices->AllocateExact(n, n);
    for (vtkIdType i = 0; i < n; ++i)
    {
        vertices->InsertNextCell(1, &i);
    }
    poly->SetVerts(vertices);

    vtkPointData* data = poly->GetPointData();
    data->AddArray(vectorArray("U", particles.u, particles.w));
    data->AddArray(scalarArray("p", particles.p));
    data->AddArray(scalarArray("rho", particles.rho));
    data->AddArray(scalarArray("mass", particles.mass));
    data->AddArray(vectorArray("wallNormal", particles.wallNormalX, particles.wallNormalZ));
    data->AddArray(scalarArray("wallDistance", particles.wallDistance));

    vtkNew<vtkUnsignedCharArray> phase;
    phase->SetName("phase");
    phase->SetNumberOfTuples(n);
    vtkNew<vtkUnsignedCharArray> kind;
    kind->SetName("kind");
    kind->SetNumberOfTuples(n);
    vtkNew<vtkLongLongArray> id;
    id->SetName("id");
    id->SetNumberOfTuples(n);
    vtkNew<vtkTypeInt32Array> patch;
    patch->SetName("patch");
    patch->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
        phase->SetValue(i, particles.phase[i]);
        kind->SetValue(i, static_cast<unsigned char>(particles.kind[i]));
        id->SetValue(i, particles.id[i]);
        patch->SetValue(i, particles.patch[i]);
    }
    data->AddArray(phase);
    data->AddArray(kind);
    data->AddArray(id);
    data->AddArray(patch);
    for (const auto& field : extra)
    {
        data->AddArray(scalarArray(field.name.c_str(), *field.values));
    }

    vtkNew<vtkDoubleArray> timeValue;
    timeValue->SetName("TimeValue");
    timeValue->InsertNextValue(time);
    poly->GetFieldData()->AddArray(timeValue);
    vtkNew<vtkLongLongArray> timeIndexValue;
    timeIndexValue->SetName("TimeIndex");
    timeIndexValue->InsertNextValue(timeIndex);
    poly->GetFieldData()->AddArray(timeIndexValue);
    vtkNew<vtkStringArray> patchNames;
    patchNames->SetName("patchNames");
    for (const auto& name : particles.patchNames)
    {
        patchNames->InsertNextValue(name);
    }
    poly->GetFieldData()->AddArray(patchNames);

    writeAtomically(path,
                    [&](const std::string& temporary)
                    {
                        VtkMessages messages;
                        vtkNew<vtkXMLPolyDataWriter> writer;
                        messages.watch(writer);
                        writer->SetFileName(temporary.c_str());
                        writer->SetInputData(poly);
                        if (encoding == ParticleFileEncoding::inlineBase64)
                        {
                            writer->SetDataModeToBinary();
                        }
                        else
                        {
                            writer->SetDataModeToAppended();
                            writer->EncodeAppendedDataOff();
                        }
                        writer->SetCompressorTypeToZLib();
                        if (writer->Write() != 1 || !messages.empty())
                        {
                            throw FatalError("cannot write particle file '" + temporary + "'" +
                                             (messages.empty() ? "" : ": ") + messages.text());
                        }
                    });
}

namespace
{
/// The PolyData of a particle file; errors name the file.
vtkSmartPointer<vtkPolyData> readPolyData(const std::string& path)
{
    if (!std::filesystem::exists(path))
    {
        throw FatalError("particle file '" + path + "' does not exist");
    }
    VtkMessages messages;
    vtkNew<vtkXMLPolyDataReader> reader;
    messages.watch(reader);
    if (!reader->CanReadFile(path.c_str()))
    {
        throw FatalError("'" + path + "' is not a readable VTK PolyData (.vtp) file");
    }
    checkArrayTypes(path);
    checkBinaryData(path);
    reader->SetParserErrorObserver(messages.command());
    reader->SetReaderErrorObserver(messages.command());
    messages.watch(reader->GetExecutive());
    reader->SetFileName(path.c_str());
    try
    {
        reader->Update();
    }
    catch (const std::bad_alloc&)
    {
        throw FatalError(path + ": truncated or corrupted: VTK ran out of memory reading it "
                                "(a count in the file is too large)");
    }
    if (!messages.empty() || reader->GetErrorCode() != 0)
    {
        throw FatalError(path + ": truncated or corrupted: " +
                         (messages.empty() ? std::string("VTK cannot read it") : messages.text()));
    }
    vtkSmartPointer<vtkPolyData> poly = reader->GetOutput();
    if (!poly || !poly->GetPoints())
    {
        throw FatalError("'" + path + "' holds no particles");
    }
    return poly;
}
} // namespace

std::vector<scalar> readParticleArray(const std::string& path, const std::string& name)
{
    const vtkSmartPointer<vtkPolyData> poly = readPolyData(path);
    vtkDataArray* array = optionalArray(poly, name.c_str(), 1, path);
    std::vector<scalar> values;
    for (vtkIdType i = 0; array && i < array->GetNumberOfTuples(); ++i)
    {
        values.push_back(array->GetComponent(i, 0));
    }
    return values;
}

ParticleSet readParticles(const std::string& path, scalar* time, long* timeIndex)
{
    const vtkSmartPointer<vtkPolyData> poly = readPolyData(path);
    const vtkIdType n = poly->GetNumberOfPoints();
    vtkDataArray* velocity = requireArray(poly, "U", 3, path);
    vtkDataArray* pressure = requireArray(poly, "p", 1, path);
    vtkDataArray* density = requireArray(poly, "rho", 1, path);
    vtkDataArray* mass = requireArray(poly, "mass", 1, path);
    vtkDataArray* normal = requireArray(poly, "wallNormal", 3, path);
    vtkDataArray* distance = requireArray(poly, "wallDistance", 1, path);
    vtkDataArray* phase = requireArray(poly, "phase", 1, path);
    vtkDataArray* kind = requireArray(poly, "kind", 1, path);
    vtkDataArray* id = requireArray(poly, "id", 1, path);
    vtkDataArray* patch = optionalArray(poly, "patch", 1, path); // older files have none

    if (time)
    {
        vtkDataArray* stored = poly->GetFieldData()->GetArray("TimeValue");
        if (stored && stored->GetNumberOfTuples() > 0)
        {
            *time = stored->GetComponent(0, 0);
        }
    }
    if (timeIndex)
    {
        vtkDataArray* stored = poly->GetFieldData()->GetArray("TimeIndex");
        const double stepCount =
            stored && stored->GetNumberOfTuples() > 0 ? stored->GetComponent(0, 0) : 0.0;
        // Refused before the conversion, which is undefined for NaN or a huge value.
        if (!(stepCount >= 0 && stepCount <= 1e15) || stepCount != std::floor(stepCount))
        {
            throw FatalError(path + ": field data 'TimeIndex' is " + numberText(stepCount) +
                             " (expected a whole number of steps from 0 to 1e15)");
        }
        *timeIndex = static_cast<long>(stepCount);
    }
    ParticleSet particles;
    particles.resize(static_cast<std::size_t>(n));
    particles.patchNames = readPatchNames(poly->GetFieldData(), path);
    const auto patchCount = static_cast<long long>(particles.patchNames.size());
    for (vtkIdType i = 0; i < n; ++i)
    {
        double point[3];
        poly->GetPoint(i, point);
        particles.x[i] = point[0];
        particles.z[i] = point[2];
        particles.u[i] = velocity->GetComponent(i, 0);
        particles.w[i] = velocity->GetComponent(i, 2);
        particles.p[i] = pressure->GetComponent(i, 0);
        particles.rho[i] = density->GetComponent(i, 0);
        particles.mass[i] = mass->GetComponent(i, 0);
        particles.wallNormalX[i] = normal->GetComponent(i, 0);
        particles.wallNormalZ[i] = normal->GetComponent(i, 2);
        particles.wallDistance[i] = distance->GetComponent(i, 0);
        particles.phase[i] = static_cast<std::uint8_t>(integerValue(phase, i, 0, 255, path));
        const double k = kind->GetComponent(i, 0);
        if (k != 0 && k != 1 && k != 2)
        {
            throw FatalError(path + ": particle " + std::to_string(i) + " has kind " +
                             numberText(k) + " (expected 0 fluid, 1 wall or 2 dummy)");
        }
        particles.kind[i] = static_cast<ParticleKind>(static_cast<int>(k));
        // Ids beyond 2^53 do not survive the double of GetComponent anyway.
        particles.id[i] = integerValue(id, i, -(1LL << 53), 1LL << 53, path);
        if (patch)
        {
            const double stored = patch->GetComponent(i, 0);
            const long long index = stored >= -2 && stored <= 1e9 && stored == std::floor(stored)
                                        ? static_cast<long long>(stored)
                                        : -2; // refused below
            if (index < ParticleSet::noPatch || index >= patchCount)
            {
                std::string valid = "-1 (no patch)";
                for (std::size_t name = 0; name < particles.patchNames.size(); ++name)
                {
                    valid += ", " + std::to_string(name) + " (" + particles.patchNames[name] + ")";
                }
                throw FatalError(path + ": particle id " + std::to_string(particles.id[i]) +
                                 " has patch " + numberText(stored) +
                                 ", which is not one of the file's patches (field data " +
                                 "patchNames): " + valid);
            }
            particles.patch[i] = static_cast<std::int32_t>(index);
        }
    }
    return particles;
}

void writeCollection(const std::string& caseDir)
{
    std::ostringstream out;
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <Collection>\n";
    for (const auto& folder : listTimeFolders(caseDir, "particles.vtp"))
    {
        out << "    <DataSet timestep=\"" << folder.name << "\" group=\"\" part=\"0\" file=\""
            << folder.name << "/particles.vtp\"/>\n";
    }
    out << "  </Collection>\n</VTKFile>\n";
    writeTextAtomically((std::filesystem::path(caseDir) / "particles.pvd").string(), out.str());
}

} // namespace ISPH
