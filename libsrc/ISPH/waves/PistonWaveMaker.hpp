#pragma once
// Piston wave maker: the wall of blockParticlesDict named `patch` (its wall row and dummy rows)
// moves rigidly along x with the paddle displacement X(t), a function of the time alone (so a
// restart continues the uninterrupted run exactly). A model of the moveBoundaries hook: before
// the predictor it sets the patch's velocity to the mean paddle velocity over the step,
// u = (X(t + dt) - X(t)) / dt, w = 0; the predictor moves the boundary particles with it, and
// the pressure equation's Neumann condition u^{n+1}.n = u_wall.n sees the moving paddle.
// Built from the `waveMaker { }` sub-dictionary of constant/waveProperties (WaveModels.hpp):
//   patch        word, required: the wall to move
//   type         regular | solitary | timeSeries
//   regular:     height H, period T, depth d (m, s, m), rampPeriods N (default 3); H at most
//                Miche's breaking limit 0.142 L tanh(kd)
//                X(t) = r(t) (S/2) sin(omega t), omega = 2 pi / T, S = H / (H/S) with Biesel's
//                transfer function H/S = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd)
//                (theory/LinearWaves.hpp), and the ramp r(t) = (1 - cos(pi t / (N T))) / 2 for
//                t < N T, 1 after (r = 0 and dr/dt = 0 at t = 0: the paddle starts at rest)
//   solitary:    amplitude a, depth d (a/d at most 0.78, McCowan's highest wave): Goring's
//                (1978) paddle dX/dt = c eta(X, t) / (d + eta),
//                c = sqrt(g (d + a)), eta the Boussinesq profile a sech^2(K (x - c (t - t0))),
//                K = sqrt(3 a / (4 d^3)). With theta = K (X - c (t - t0)) the equation gives
//                dX = -(a / (K d)) sech^2(theta) dtheta, so X = (S/2)(1 - tanh theta), an
//                implicit equation for X(t) solved by bisection, total stroke S = 2 a / (K d)
//                = sqrt(16 a d / 3); t0 = 4 / (K c) puts theta(0) near 4, and X(0) is
//                subtracted so the paddle starts at its position
//   timeSeries:  file (relative to the case): lines `time displacement` (s, m), `#` comments,
//                times strictly increasing, at least two rows; X(t) interpolated linearly, held
//                at the first value before the first time and at the last after the last.
// X is the displacement from where blockParticles put the paddle (X = 0 at t = 0).

#include "ISPH/models/ParticleModel.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace ISPH
{

/// A paddle displacement read from a two-column file (time, displacement), linearly
/// interpolated. Throws FatalError naming the file (and line) when it cannot be read, a line
/// does not hold two numbers, the times do not increase or there are fewer than two rows.
class PaddleTimeSeries
{
public:
    PaddleTimeSeries() = default;
    explicit PaddleTimeSeries(const std::string& file);
    /// From a text in the file's format; `name` stands for the file in messages.
    static PaddleTimeSeries fromText(const std::string& text, const std::string& name);

    scalar operator()(scalar t) const;
    std::size_t size() const { return time_.size(); }
    scalar startTime() const { return time_.front(); }
    scalar endTime() const { return time_.back(); }
    /// Largest minus smallest displacement.
    scalar stroke() const;

private:
    std::vector<scalar> time_, displacement_;
};

/// The ramp r(t) = (1 - cos(pi t / tr)) / 2 for 0 <= t < tr, 0 before, 1 after (tr > 0;
/// tr = 0 gives 1 for t >= 0).
scalar waveMakerRamp(scalar t, scalar rampTime);

/// The fluid column next to a wall: its height (m) and the wall row's particle spacing (m).
struct FluidColumn
{
    scalar depth;
    scalar spacing;
};

/// The fluid column next to the wall `patch`: the fluid particles within two spacings of its
/// wall row (on the side its normals point to), from half a spacing below the lowest to half
/// a spacing above the highest; the spacing is the wall row's. Depth NaN where it cannot tell
/// (a wall row of fewer than two heights, no fluid beside it).
FluidColumn fluidColumnNextTo(const ParticleSet& particles, std::int32_t patch);

class PistonWaveMaker final : public ParticleModel
{
public:
    enum class Type
    {
        regular,
        solitary,
        timeSeries
    };

    /// `dict` is waveMaker { } of constant/waveProperties; `caseDir` resolves the timeSeries
    /// file; g the magnitude of gravity. Throws FatalError for a missing patch (listing the
    /// patch names) or a bad keyword.
    PistonWaveMaker(const Dictionary& dict, const ParticleSet& particles, scalar g,
                    const std::string& caseDir);

    /// The paddle displacement X(t) (m).
    scalar displacement(scalar t) const;
    /// Stroke S (m): regular the full stroke of the steady motion, solitary Goring's total
    /// travel sqrt(16 a d / 3) (less the start offset), timeSeries max - min of the file.
    scalar stroke() const { return stroke_; }
    Type waveType() const { return type_; }
    /// One line for the start-up log: type, patch, stroke, period, ramp.
    std::string summary() const;
    /// A warning when `depth` differs from the fluid column at the paddle by more than two
    /// spacings and the wave's height (the wave theory would not be the flume's); else empty.
    std::string depthWarning() const;

    void moveBoundaries(StepContext& step) override;

private:
    Type type_;
    word patchName_;
    std::int32_t patch_;
    scalar g_;
    // regular
    scalar height_ = 0, period_ = 0, depth_ = 0, rampPeriods_ = 0, waveNumber_ = 0;
    // solitary
    scalar amplitude_ = 0, celerity_ = 0, K_ = 0, t0_ = 0, offset_ = 0;
    PaddleTimeSeries series_;
    std::string file_;
    scalar stroke_ = 0;
    FluidColumn paddleColumn_; // at start-up

    scalar goringPosition(scalar t) const;
};

} // namespace ISPH
