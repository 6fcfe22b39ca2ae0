#include "ISPH/waves/PistonWaveMaker.hpp"

#include "ISPH/core/Error.hpp"
#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/theory/LinearWaves.hpp"
#include "ISPH/theory/SolitaryWave.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <vector>

namespace ISPH
{

PaddleTimeSeries::PaddleTimeSeries(const std::string& file)
{
    std::ifstream in(file);
    if (!in)
    {
        throw FatalError("cannot open the paddle time series '" + file + "'");
    }
    std::stringstream text;
    text << in.rdbuf();
    *this = fromText(text.str(), file);
}

PaddleTimeSeries PaddleTimeSeries::fromText(const std::string& text, const std::string& name)
{
    PaddleTimeSeries series;
    std::istringstream in(text);
    std::string line;
    int number = 0;
    while (std::getline(in, line))
    {
        ++number;
        const std::string content = line.substr(0, line.find('#'));
        std::istringstream fields(content);
        std::string first;
        if (!(fields >> first))
        {
            continue; // blank or comment
        }
        std::istringstream values(content);
        scalar t = 0, x = 0;
        std::string extra;
        if (!(values >> t >> x) || (values >> extra) || !std::isfinite(t) || !std::isfinite(x))
        {
            throw FatalError(name + ":" + std::to_string(number) +
                             ": expected two numbers 'time displacement', found '" + content + "'");
        }
        if (!series.time_.empty() && !(t > series.time_.back()))
        {
            throw FatalError(name + ":" + std::to_string(number) + ": time " + formatScalar(t) +
                             " does not increase (previous " + formatScalar(series.time_.back()) +
                             ")");
        }
        series.time_.push_back(t);
        series.displacement_.push_back(x);
    }
    if (series.time_.size() < 2)
    {
        throw FatalError(name +
                         ": a paddle time series needs at least two rows 'time "
                         "displacement', found " +
                         std::to_string(series.time_.size()));
    }
    return series;
}

scalar PaddleTimeSeries::operator()(scalar t) const
{
    if (t <= time_.front())
    {
        return displacement_.front();
    }
    if (t >= time_.back())
    {
        return displacement_.back();
    }
    const auto upper = std::upper_bound(time_.begin(), time_.end(), t);
    const std::size_t j = static_cast<std::size_t>(upper - time_.begin());
    const scalar s = (t - time_[j - 1]) / (time_[j] - time_[j - 1]);
    return displacement_[j - 1] + s * (displacement_[j] - displacement_[j - 1]);
}

scalar PaddleTimeSeries::stroke() const
{
    const auto [lo, hi] = std::minmax_element(displacement_.begin(), displacement_.end());
    return *hi - *lo;
}

scalar waveMakerRamp(scalar t, scalar rampTime)
{
    if (t < 0)
    {
        return 0;
    }
    if (t >= rampTime)
    {
        return 1;
    }
    return 0.5 * (1 - std::cos(pi * t / rampTime));
}

FluidColumn fluidColumnNextTo(const ParticleSet& particles, std::int32_t patch)
{
    FluidColumn column{std::numeric_limits<scalar>::quiet_NaN(), 0};
    std::vector<scalar> heights;
    scalar side = 0;
    scalar leftmost = std::numeric_limits<scalar>::infinity(), rightmost = -leftmost;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.patch[i] == patch && particles.kind[i] == ParticleKind::wall)
        {
            heights.push_back(particles.z[i]);
            leftmost = std::min(leftmost, particles.x[i]);
            rightmost = std::max(rightmost, particles.x[i]);
            side += particles.wallNormalX[i];
        }
    }
    std::sort(heights.begin(), heights.end());
    scalar spacing = std::numeric_limits<scalar>::infinity();
    for (std::size_t k = 1; k < heights.size(); ++k)
    {
        if (heights[k] - heights[k - 1] > 1e-9 * std::abs(heights[k]))
        {
            spacing = std::min(spacing, heights[k] - heights[k - 1]);
        }
    }
    if (!std::isfinite(spacing) || side == 0)
    {
        return column;
    }
    // The face is the wall row's particle nearest the fluid (the normals point to it).
    side = side > 0 ? 1.0 : -1.0;
    const scalar face = side > 0 ? rightmost : leftmost;
    scalar lowest = std::numeric_limits<scalar>::infinity(), highest = -lowest;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        const scalar distance = side * (particles.x[i] - face);
        if (particles.kind[i] == ParticleKind::fluid && distance > 0 && distance <= 2 * spacing)
        {
            lowest = std::min(lowest, particles.z[i]);
            highest = std::max(highest, particles.z[i]);
        }
    }
    column.spacing = spacing;
    if (highest >= lowest)
    {
        column.depth = highest - lowest + spacing;
    }
    return column;
}

namespace
{
scalar positive(const Dictionary& dict, const std::string& keyword)
{
    const scalar value = dict.get<scalar>(keyword);
    if (!(value > 0))
    {
        dict.error(keyword, "must be positive, got " + formatScalar(value));
    }
    return value;
}
} // namespace

PistonWaveMaker::PistonWaveMaker(const Dictionary& dict, const ParticleSet& particles, scalar g,
                                 const std::string& caseDir)
    : ParticleModel("waveMaker", moveBoundariesHook), g_(g)
{
    // The type first: a misspelt one is the error to report, not the keywords it would need.
    const word type = dict.getWord("type", {"regular", "solitary", "timeSeries"});
    patchName_ = dict.get<word>("patch");
    try
    {
        patch_ = particles.patchIndex(patchName_);
    }
    catch (const FatalError& e)
    {
        dict.error("patch", e.what());
    }
    paddleColumn_ = fluidColumnNextTo(particles, patch_);
    if (type == "regular")
    {
        type_ = Type::regular;
        height_ = positive(dict, "height");
        period_ = positive(dict, "period");
        depth_ = positive(dict, "depth");
        rampPeriods_ = dict.getOrDefault<scalar>("rampPeriods", 3.0);
        if (!(rampPeriods_ >= 0))
        {
            dict.error("rampPeriods", "must not be negative, got " + formatScalar(rampPeriods_));
        }
        waveNumber_ = waveNumber(2 * pi / period_, depth_, g_);
        // Miche's (1944) limit: a higher wave of this period and depth breaks at the paddle.
        const scalar highest = 0.142 * (2 * pi / waveNumber_) * std::tanh(waveNumber_ * depth_);
        if (height_ > highest)
        {
            std::ostringstream message;
            message << "H = " << height_
                    << " m exceeds the breaking limit 0.142 L tanh(kd) = " << std::setprecision(3)
                    << highest << " m (Miche) of a wave of this period and depth";
            dict.error("height", message.str());
        }
        stroke_ = height_ / pistonHeightToStroke(waveNumber_, depth_);
    }
    else if (type == "solitary")
    {
        type_ = Type::solitary;
        amplitude_ = positive(dict, "amplitude");
        depth_ = positive(dict, "depth");
        // The highest solitary wave, a/d = 0.78 (McCowan 1894): a higher one breaks at once.
        if (amplitude_ > 0.78 * depth_)
        {
            dict.error("amplitude", "a/d = " + formatScalar(amplitude_ / depth_) +
                                        " exceeds 0.78, the highest solitary wave (McCowan)");
        }
        celerity_ = solitaryWaveCelerity(amplitude_, depth_, g_);
        K_ = std::sqrt(3 * amplitude_ / (4 * depth_ * depth_ * depth_));
        t0_ = 4 / (K_ * celerity_);
        offset_ = 0;
        offset_ = goringPosition(0);
        stroke_ = 2 * amplitude_ / (K_ * depth_) - offset_;
    }
    else
    {
        type_ = Type::timeSeries;
        file_ = dict.get<word>("file");
        const std::string path =
            (!file_.empty() && file_[0] == '/') ? file_ : caseDir + "/" + file_;
        try
        {
            series_ = PaddleTimeSeries(path);
        }
        catch (const FatalError& e)
        {
            dict.error("file", e.what());
        }
        stroke_ = series_.stroke();
    }
}

scalar PistonWaveMaker::goringPosition(scalar t) const
{
    // X = (S/2)(1 - tanh(K (X - c (t - t0)))): the right side falls with X, so the root in
    // [0, S] is unique; bisection to the last bit keeps X a pure function of t.
    const scalar S = 2 * amplitude_ / (K_ * depth_);
    const scalar tau = t - t0_;
    scalar lo = 0, hi = S;
    for (int it = 0; it < 200 && hi - lo > 0; ++it)
    {
        const scalar mid = 0.5 * (lo + hi);
        if (mid == lo || mid == hi)
        {
            break;
        }
        const scalar f = mid - 0.5 * S * (1 - std::tanh(K_ * (mid - celerity_ * tau)));
        (f > 0 ? hi : lo) = mid;
    }
    return 0.5 * (lo + hi) - offset_;
}

scalar PistonWaveMaker::displacement(scalar t) const
{
    switch (type_)
    {
    case Type::regular:
        return waveMakerRamp(t, rampPeriods_ * period_) * 0.5 * stroke_ *
               std::sin(2 * pi * t / period_);
    case Type::solitary:
        return t <= 0 ? 0.0 : goringPosition(t);
    case Type::timeSeries:
        return series_(t);
    }
    return 0;
}

std::string PistonWaveMaker::summary() const
{
    std::ostringstream out;
    out << "Wave maker on patch '" << patchName_ << "': ";
    switch (type_)
    {
    case Type::regular:
        out << "regular, H = " << height_ << " m, period " << period_ << " s, depth " << depth_
            << " m, k = " << waveNumber_ << " rad/m, L = " << 2 * pi / waveNumber_
            << " m, H/S = " << pistonHeightToStroke(waveNumber_, depth_) << ", stroke " << stroke_
            << " m, ramp " << rampPeriods_ << " periods (" << rampPeriods_ * period_ << " s)";
        break;
    case Type::solitary:
        out << "solitary (Goring), a = " << amplitude_ << " m, depth " << depth_
            << " m, c = " << celerity_ << " m/s, stroke " << stroke_
            << " m, paddle fastest at t = " << t0_ << " s, no ramp";
        break;
    case Type::timeSeries:
        out << "timeSeries '" << file_ << "', " << series_.size() << " rows over "
            << series_.startTime() << "-" << series_.endTime() << " s, stroke " << stroke_
            << " m, no ramp";
        break;
    }
    return out.str();
}

std::string PistonWaveMaker::depthWarning() const
{
    if (type_ == Type::timeSeries || !std::isfinite(paddleColumn_.depth))
    {
        return {};
    }
    // The wave's own height and a restart's moved particles are allowed for.
    const scalar allowed =
        2 * paddleColumn_.spacing + (type_ == Type::regular ? height_ : amplitude_);
    if (std::abs(paddleColumn_.depth - depth_) <= allowed)
    {
        return {};
    }
    std::ostringstream message;
    message << "Warning: constant/waveProperties: waveMaker depth " << depth_
            << " m differs from the fluid column next to patch '" << patchName_ << "', "
            << std::setprecision(4) << paddleColumn_.depth
            << " m: the stroke and the wave theory are those of the depth given\n";
    return message.str();
}

void PistonWaveMaker::moveBoundaries(StepContext& step)
{
    // The mean paddle velocity over the step: the step ends with the paddle at r^n + dt u =
    // X(t + dt) (to rounding), and the Neumann condition of the PPE takes u as the wall's.
    const scalar velocity = (displacement(step.time + step.dt) - displacement(step.time)) / step.dt;
    ParticleSet& particles = step.particles;
    const auto n = static_cast<long>(particles.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        if (particles.patch[i] == patch_)
        {
            particles.u[i] = velocity;
            particles.w[i] = 0;
        }
    }
}

} // namespace ISPH
