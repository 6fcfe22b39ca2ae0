#include "ISPH/analysis/WaveProbes.hpp"

#include "ISPH/core/Error.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <fstream>
#include <sstream>

namespace ISPH
{

GaugeRecords readSurfaceElevation(const std::string& path)
{
    std::ifstream in(path);
    if (!in)
    {
        throw FatalError(path + ": cannot be read (no surfaceElevation data; declare a "
                                "surfaceElevation function object in system/controlDict)");
    }
    GaugeRecords records;
    bool header = false;
    std::string line;
    int lineNumber = 0;
    while (std::getline(in, line))
    {
        ++lineNumber;
        if (line.empty())
        {
            continue;
        }
        if (line[0] == '#')
        {
            // The gauge columns, "z(x=0.5) [m]"; older files call the same height
            // "eta(x=0.5) [m]".
            for (const std::string label : {"  z(x=", "  eta(x="})
            {
                for (std::size_t at = line.find(label); at != std::string::npos;
                     at = line.find(label, at + 1))
                {
                    records.x.push_back(std::stod(line.substr(at + label.size())));
                    header = true;
                }
            }
            continue;
        }
        if (!header)
        {
            throw FatalError(path + ": no '# time [s]  z(x=...) [m]' header before line " +
                             std::to_string(lineNumber));
        }
        std::istringstream row(line);
        std::vector<scalar> values;
        std::string token;
        while (row >> token)
        {
            values.push_back(token == "nan" || token == "-nan" ? std::nan("") : std::stod(token));
        }
        if (values.size() != records.x.size() + 1)
        {
            throw FatalError(path + ":" + std::to_string(lineNumber) + ": expected " +
                             std::to_string(records.x.size() + 1) + " columns, found " +
                             std::to_string(values.size()));
        }
        records.time.push_back(values[0]);
        records.eta.resize(records.x.size());
        for (std::size_t g = 0; g < records.x.size(); ++g)
        {
            records.eta[g].push_back(values[g + 1]);
        }
    }
    if (!header)
    {
        throw FatalError(path + ": no gauge header '# time [s]  z(x=...) [m]'");
    }
    records.eta.resize(records.x.size());
    return records;
}

void appendRecords(GaugeRecords& records, const GaugeRecords& later)
{
    if (records.x.empty())
    {
        records = later;
        return;
    }
    if (records.x != later.x)
    {
        throw FatalError("surfaceElevation: the gauges of a restart differ from the earlier run's");
    }
    if (later.time.empty())
    {
        return;
    }
    std::size_t keep = 0;
    while (keep < records.time.size() && records.time[keep] < later.time.front())
    {
        ++keep;
    }
    records.time.resize(keep);
    records.time.insert(records.time.end(), later.time.begin(), later.time.end());
    for (std::size_t g = 0; g < records.x.size(); ++g)
    {
        records.eta[g].resize(keep);
        records.eta[g].insert(records.eta[g].end(), later.eta[g].begin(), later.eta[g].end());
    }
}

void windowSamples(const GaugeRecords& records, std::size_t gauge, scalar t0, scalar t1,
                   std::vector<scalar>& t, std::vector<scalar>& eta)
{
    t.clear();
    eta.clear();
    for (std::size_t i = 0; i < records.time.size(); ++i)
    {
        const scalar value = records.eta[gauge][i];
        if (records.time[i] >= t0 && records.time[i] <= t1 && std::isfinite(value))
        {
            t.push_back(records.time[i]);
            eta.push_back(value);
        }
    }
}

ZeroCrossingWaves zeroCrossingWaves(const std::vector<scalar>& t, const std::vector<scalar>& eta)
{
    ZeroCrossingWaves result;
    if (eta.size() < 3)
    {
        return result;
    }
    scalar mean = 0;
    for (const scalar e : eta)
    {
        mean += e;
    }
    mean /= static_cast<scalar>(eta.size());
    scalar variance = 0;
    for (const scalar e : eta)
    {
        variance += (e - mean) * (e - mean);
    }
    // Up-crossings of the mean level, interpolated in time. A crossing counts only after the
    // record has been below mean - band (a hysteresis of a quarter of the standard deviation),
    // so that noise about the mean level does not split a wave.
    const scalar band = 0.25 * std::sqrt(variance / static_cast<scalar>(eta.size()));
    std::vector<std::size_t> index;
    std::vector<scalar> when;
    bool armed = false;
    for (std::size_t i = 1; i < eta.size(); ++i)
    {
        armed = armed || eta[i - 1] < mean - band;
        if (armed && eta[i - 1] < mean && eta[i] >= mean)
        {
            index.push_back(i);
            when.push_back(t[i - 1] +
                           (t[i] - t[i - 1]) * (mean - eta[i - 1]) / (eta[i] - eta[i - 1]));
            armed = false;
        }
    }
    scalar heights = 0;
    for (std::size_t w = 1; w < index.size(); ++w)
    {
        scalar crest = eta[index[w - 1]];
        scalar trough = crest;
        for (std::size_t i = index[w - 1]; i < index[w]; ++i)
        {
            crest = std::max(crest, eta[i]);
            trough = std::min(trough, eta[i]);
        }
        heights += crest - trough;
        ++result.waves;
    }
    if (result.waves > 0)
    {
        result.height = heights / result.waves;
        result.period = (when.back() - when.front()) / result.waves;
    }
    return result;
}

scalar firstHarmonicHeight(const std::vector<scalar>& t, const std::vector<scalar>& eta,
                           scalar omega)
{
    const Eigen::Index n = static_cast<Eigen::Index>(t.size());
    if (n < 3)
    {
        throw FatalError("first-harmonic height: fewer than 3 samples in the window");
    }
    Eigen::MatrixXd A(n, 3);
    Eigen::VectorXd b(n);
    for (Eigen::Index i = 0; i < n; ++i)
    {
        const scalar phase = omega * (t[i] - t[0]);
        A(i, 0) = 1;
        A(i, 1) = std::cos(phase);
        A(i, 2) = std::sin(phase);
        b(i) = eta[i];
    }
    const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
    return 2 * std::hypot(c(1), c(2));
}

LineFit fitLine(const std::vector<scalar>& x, const std::vector<scalar>& y)
{
    LineFit line;
    const auto n = static_cast<scalar>(x.size());
    scalar xMean = 0, yMean = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        xMean += x[i] / n;
        yMean += y[i] / n;
    }
    scalar sxy = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        line.sxx += (x[i] - xMean) * (x[i] - xMean);
        sxy += (x[i] - xMean) * (y[i] - yMean);
    }
    line.slope = line.sxx > 0 ? sxy / line.sxx : 0;
    line.intercept = yMean - line.slope * xMean;
    if (x.size() > 2 && line.sxx > 0)
    {
        scalar residuals = 0;
        for (std::size_t i = 0; i < x.size(); ++i)
        {
            const scalar r = y[i] - (line.intercept + line.slope * x[i]);
            residuals += r * r;
        }
        line.slopeError = std::sqrt(residuals / (n - 2) / line.sxx);
    }
    return line;
}

DecayFit fitExponentialDecay(const std::vector<scalar>& x, const std::vector<scalar>& H,
                             scalar xMin, scalar xMax)
{
    std::vector<scalar> xs, ys;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        if (x[i] >= xMin && x[i] <= xMax && H[i] > 0 && std::isfinite(H[i]))
        {
            xs.push_back(x[i]);
            ys.push_back(std::log(H[i]));
        }
    }
    DecayFit fit;
    fit.points = xs.size();
    if (xs.size() < 2)
    {
        throw FatalError("k_i fit: fewer than two gauges with a wave height in x = [" +
                         std::to_string(xMin) + ", " + std::to_string(xMax) + "] m");
    }
    const LineFit line = fitLine(xs, ys);
    if (!(line.sxx > 0))
    {
        throw FatalError("k_i fit: the gauges in the fit range share one x");
    }
    fit.ki = -line.slope;
    fit.H0 = std::exp(line.intercept);
    fit.kiError = line.slopeError;
    return fit;
}

} // namespace ISPH
