#include "ISPH/io/ParticleIO.hpp"

#include "ISPH/case/TimeFolders.hpp"
#include "ISPH/core/Error.hpp"
#include "ISPH/io/AtomicFile.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkLongLongArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <filesystem>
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
vtkDataArray* optionalArray(vtkPointData* data, const char* name, int components,
                            const std::string& path)
{
    vtkDataArray* array = data->GetArray(name);
    if (array && array->GetNumberOfComponents() != components)
    {
        throw FatalError(path + ": array '" + name + "' has " +
                         std::to_string(array->GetNumberOfComponents()) + " components, expected " +
                         std::to_string(components));
    }
    return array;
}

vtkDataArray* requireArray(vtkPointData* data, const char* name, int components,
                           const std::string& path)
{
    vtkDataArray* array = optionalArray(data, name, components, path);
    if (!array)
    {
        throw FatalError(path + ": particle file has no array '" + name + "'");
    }
    return array;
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

} // namespace

void writeParticles(const std::string& path, const ParticleSet& particles, scalar time,
                    const std::vector<OutputField>& extra, long timeIndex)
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
                        vtkNew<vtkXMLPolyDataWriter> writer;
                        writer->SetFileName(temporary.c_str());
                        writer->SetInputData(poly);
                        writer->SetDataModeToAppended();
                        writer->EncodeAppendedDataOff();
                        writer->SetCompressorTypeToZLib();
                        if (writer->Write() != 1)
                        {
                            throw FatalError("cannot write particle file '" + temporary + "'");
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
    vtkNew<vtkXMLPolyDataReader> reader;
    if (!reader->CanReadFile(path.c_str()))
    {
        throw FatalError("'" + path + "' is not a readable VTK PolyData (.vtp) file");
    }
    reader->SetFileName(path.c_str());
    reader->Update();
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
    vtkDataArray* array = optionalArray(poly->GetPointData(), name.c_str(), 1, path);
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
    vtkPointData* data = poly->GetPointData();
    vtkDataArray* velocity = requireArray(data, "U", 3, path);
    vtkDataArray* pressure = requireArray(data, "p", 1, path);
    vtkDataArray* density = requireArray(data, "rho", 1, path);
    vtkDataArray* mass = requireArray(data, "mass", 1, path);
    vtkDataArray* normal = requireArray(data, "wallNormal", 3, path);
    vtkDataArray* distance = requireArray(data, "wallDistance", 1, path);
    vtkDataArray* phase = requireArray(data, "phase", 1, path);
    vtkDataArray* kind = requireArray(data, "kind", 1, path);
    vtkDataArray* id = requireArray(data, "id", 1, path);
    vtkDataArray* patch = optionalArray(data, "patch", 1, path); // older files have none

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
        *timeIndex = stored && stored->GetNumberOfTuples() > 0
                         ? static_cast<long>(stored->GetComponent(0, 0))
                         : 0;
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
        particles.phase[i] = static_cast<std::uint8_t>(phase->GetComponent(i, 0));
        const auto k = static_cast<int>(kind->GetComponent(i, 0));
        if (k < 0 || k > 2)
        {
            throw FatalError(path + ": particle " + std::to_string(i) + " has kind " +
                             std::to_string(k) + " (expected 0 fluid, 1 wall or 2 dummy)");
        }
        particles.kind[i] = static_cast<ParticleKind>(k);
        particles.id[i] = static_cast<label>(id->GetComponent(i, 0));
        if (patch)
        {
            const auto index = static_cast<long long>(patch->GetComponent(i, 0));
            if (index < ParticleSet::noPatch || index >= patchCount)
            {
                std::string valid = "-1 (no patch)";
                for (std::size_t name = 0; name < particles.patchNames.size(); ++name)
                {
                    valid += ", " + std::to_string(name) + " (" + particles.patchNames[name] + ")";
                }
                throw FatalError(path + ": particle id " + std::to_string(particles.id[i]) +
                                 " has patch " + std::to_string(index) +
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
