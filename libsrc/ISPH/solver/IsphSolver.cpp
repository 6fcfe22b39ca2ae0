#include "ISPH/solver/IsphSolver.hpp"

#include "ISPH/boundaries/BoundaryPressure.hpp"
#include "ISPH/boundaries/WallPenetration.hpp"
#include "ISPH/core/Error.hpp"
#include "ISPH/io/ParticleIO.hpp"
#include "ISPH/sph/InterParticleAverage.hpp"
#include "ISPH/viscous/LaminarViscosity.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace ISPH
{

namespace
{
std::atomic<bool> stopRequested{false};

void onSignal(int)
{
    stopRequested = true;
}

} // namespace

void IsphSolver::requestStop()
{
    stopRequested = true;
}

IsphSolver::IsphSolver(const Case& runCase, std::ostream& log)
    : case_(runCase), log_(log), phases_(runCase.readDict("constant/transportProperties")),
      g_(runCase.readGravity()), domain_(Domain::read(runCase.readDict("constant/domain"))),
      timeStep_(runCase.controlDict(), runCase.time().deltaT),
      report_(log, runCase.time().startTime, runCase.time().endTime,
              runCase.controlDict().getOrDefault<scalar>("progressInterval", 5.0))
{
    const Dictionary schemes = runCase.readDict("system/isphSchemes");
    const Dictionary solution = runCase.readDict("system/isphSolution");

    kernel_ = Kernel::New(schemes.subDict("kernel"), domain_.dp);
    table_ = std::make_unique<KernelTable>(*kernel_);
    sigma0_ = latticeNumberDensity(*table_, domain_.dp);
    // Normalise the kernel gradient so that eqs. 4-5 are exact for linear fields on the lattice
    // (their raw second moment M2 is 0.92 for the hybrid kernel at h = 1.3 dp).
    gradientScale_ = 1 / latticeGradientMoment(*table_, domain_.dp, sigma0_);

    ppe_ = std::make_unique<PressurePoissonEquation>(solution.subDict("pressure"));
    if (solution.isDict("freeSurface"))
    {
        freeSurface_.emplace(solution.subDict("freeSurface"), sigma0_);
        fields_.mirrorParticles =
            solution.subDict("freeSurface").getOrDefault<bool>("mirrorParticles", true);
        // Water at a free surface cannot sustain tension: a negative solution of the Poisson
        // equation (a wall sucking at fluid that leaves it) is cut to zero.
        clampNegativePressure_ =
            solution.subDict("freeSurface").getOrDefault<bool>("clampNegativePressure", true);
    }
    const Dictionary& incompressibility = solution.subDictOrEmpty("incompressibility");
    nCorrectors_ = incompressibility.getOrDefault<int>("nCorrectors", 1);
    correctionTolerance_ = incompressibility.getOrDefault<scalar>("tolerance", 0.0);
    correctorSolverTolerance_ = incompressibility.getOrDefault<scalar>("solverTolerance", 0.0);
    if (nCorrectors_ < 0 || nCorrectors_ > 20)
    {
        incompressibility.error("nCorrectors", "must be between 0 and 20");
    }
    const Dictionary& corrections = solution.subDictOrEmpty("corrections");
    if (corrections.isDict("XSPH"))
    {
        xsph_.emplace(corrections.subDict("XSPH"));
    }
    if (corrections.isDict("collision"))
    {
        collision_.emplace(corrections.subDict("collision"), domain_.dp);
    }
    if (corrections.isDict("shifting"))
    {
        scalar Wdp, dWdr;
        table_->evaluate(domain_.dp, Wdp, dWdr);
        shifting_.emplace(corrections.subDict("shifting"), kernel_->h(), domain_.dp, Wdp);
    }
    reorderInterval_ = solution.getOrDefault<int>("reorderInterval", 20);
    wallDistance_ = solution.getOrDefault<scalar>("minWallDistance", 0.25);
    if (!(wallDistance_ >= 0 && wallDistance_ < 0.5))
    {
        solution.error("minWallDistance",
                       "the closest approach to a wall surface (in dp) must lie in [0, 0.5)");
    }
    maxFailedSolves_ = solution.getOrDefault<int>("maxFailedSolves", 5);

    for (std::size_t p = 0; p < phases_.size(); ++p)
    {
        nuMax_ = std::max(nuMax_, phases_[p].nu);
    }
    viscous_ = nuMax_ > 0;

    // Start time folder.
    const TimeFolder start = runCase.startFolder();
    time_ = start.value;
    particles_ = readParticles(runCase.path(start.name + "/particles.vtp"), &time_);
    for (std::size_t i = 0; i < particles_.size(); ++i)
    {
        if (particles_.phase[i] >= phases_.size())
        {
            throw FatalError(runCase.path(start.name + "/particles.vtp") + ": particle " +
                             std::to_string(particles_.id[i]) + " has phase " +
                             std::to_string(particles_.phase[i]) +
                             " but transportProperties lists " + std::to_string(phases_.size()) +
                             " phases");
        }
    }
    fields_.resize(particles_.size());
    setViscosity();
    hasWalls_ = particles_.count(ParticleKind::fluid) < particles_.size();
    neighbours_ = std::make_unique<NeighbourList>(domain_, *table_);
    neighbours_->setGradientScale(gradientScale_);
    // Particle masses consistent with the kernel (Hu & Adams): m = rho0 / sigma0, so that
    // rho = m sigma equals the phase density on the lattice.
    for (std::size_t i = 0; i < particles_.size(); ++i)
    {
        particles_.mass[i] = phases_[particles_.phase[i]].rho / sigma0_;
    }
    surfaceOutput_.resize(particles_.size());

    schemes.reportUnused(std::cerr);
    solution.reportUnused(std::cerr);
    runCase.controlDict().reportUnused(std::cerr);
    phases_.dict().reportUnused(std::cerr);

    log_ << "Particles: " << particles_.size() << " (fluid "
         << particles_.count(ParticleKind::fluid) << ", wall "
         << particles_.count(ParticleKind::wall) << ", dummy "
         << particles_.count(ParticleKind::dummy) << "), dp = " << domain_.dp << " m\n"
         << "Kernel: " << kernel_->type() << ", h = " << kernel_->h() << " m\n"
         << "Pressure solver: " << ppe_->solver().type()
         << ", incompressibility correctors: " << nCorrectors_ << "\n"
         << "Models: free surface " << (freeSurface_ ? "on" : "off") << ", viscosity "
         << (viscous_ ? "on" : "off") << ", XSPH " << (xsph_ ? "on" : "off") << ", collision "
         << (collision_ ? "on" : "off") << ", shifting " << (shifting_ ? "on" : "off") << "\n"
         << "Starting from time " << time_ << "\n"
         << std::endl;
}

scalar IsphSolver::nextDeltaT() const
{
    scalar u2 = 0;
    const auto n = static_cast<long>(particles_.size());
#pragma omp parallel for reduction(max : u2)
    for (long i = 0; i < n; ++i)
    {
        u2 = std::max(u2, particles_.u[i] * particles_.u[i] + particles_.w[i] * particles_.w[i]);
    }
    return timeStep_.deltaT(std::sqrt(u2), nuMax_, mag(g_), domain_.dp);
}

void IsphSolver::wrapPeriodic()
{
    const auto n = static_cast<long>(particles_.size());
    const vector size = domain_.size();
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        if (domain_.periodicX)
        {
            particles_.x[i] -= size.x * std::floor((particles_.x[i] - domain_.min.x) / size.x);
        }
        if (domain_.periodicZ)
        {
            particles_.z[i] -= size.z * std::floor((particles_.z[i] - domain_.min.z) / size.z);
        }
    }
}

void IsphSolver::setViscosity()
{
    // Newtonian phases: mu = rho nu, constant; only a reordering of the particles changes it.
    for (std::size_t i = 0; i < particles_.size(); ++i)
    {
        fields_.mu[i] = phases_[particles_.phase[i]].rho * phases_[particles_.phase[i]].nu;
    }
}

void IsphSolver::correctVelocity(const std::vector<scalar>& pressure, vector g, scalar dt)
{
    // Eq. 6: u <- u - dt (grad P / rho), with the wall condition of the velocity being projected.
    const auto n = static_cast<long>(particles_.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        fields_.ax[i] = 0;
        fields_.az[i] = 0;
    }
    addPressureAcceleration(*neighbours_, particles_, fields_, pressure, particles_.u, particles_.w,
                            dt, g, fields_.ax, fields_.az);
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        particles_.u[i] += dt * fields_.ax[i];
        particles_.w[i] += dt * fields_.az[i];
    }
}

void IsphSolver::predictor(scalar dt)
{
    // u* = u^n + dt (g + (1/rho) div tau) (eq. 2 without pressure), r* = r^n + dt u*.
    const auto n = static_cast<long>(particles_.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        fields_.xOld[i] = particles_.x[i];
        fields_.zOld[i] = particles_.z[i];
        fields_.uOld[i] = particles_.u[i];
        fields_.wOld[i] = particles_.w[i];
        fields_.ax[i] = particles_.kind[i] == ParticleKind::fluid ? g_.x : 0.0;
        fields_.az[i] = particles_.kind[i] == ParticleKind::fluid ? g_.z : 0.0;
    }
    if (viscous_)
    {
        addViscousAcceleration(*neighbours_, particles_, fields_.sigma, fields_.mu, domain_.dp,
                               fields_.ax, fields_.az);
    }
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        if (particles_.kind[i] == ParticleKind::fluid)
        {
            particles_.u[i] += dt * fields_.ax[i];
            particles_.w[i] += dt * fields_.az[i];
        }
        // Boundary particles move rigidly with their prescribed velocity.
        particles_.x[i] += dt * particles_.u[i];
        particles_.z[i] += dt * particles_.w[i];
    }
    wrapPeriodic();
}

void IsphSolver::projection(scalar dt)
{
    {
        auto timer = report_.time(Stage::ppeAssembly);
        ppe_->assemble(*neighbours_, particles_, fields_);
        ppe_->setSource(*neighbours_, particles_, fields_, particles_.u, particles_.w, dt, g_);
    }
    PoissonSolver::SolveResult result;
    {
        auto timer = report_.time(Stage::ppeSolve);
        result = ppe_->solve(particles_.p);
        if (clampNegativePressure_)
        {
            for (auto& value : particles_.p)
            {
                value = std::max(value, 0.0);
            }
        }
    }
    lastIterations_ = result.iterations;
    lastResidual_ = result.residual;
    failedSolves_ = result.converged ? 0 : failedSolves_ + 1;
    if (failedSolves_ >= maxFailedSolves_)
    {
        std::ostringstream message;
        message
            << "the pressure Poisson equation did not converge for " << failedSolves_
            << " steps in a row (last: " << result.iterations << " iterations, residual "
            << result.residual << ", " << ppe_->unknowns() << " unknowns) at time " << time_
            << "; lower the time step (maxCo) or raise maxIter/tolerance in system/isphSolution";
        throw FatalError(message.str());
    }
    // Corrector, eq. 6: u^{n+1} = u* - dt (grad P / rho).
    auto timer = report_.time(Stage::corrector);
    correctVelocity(particles_.p, g_, dt);
}

void IsphSolver::incompressibilityCorrection(scalar dt)
{
    // Eq. 12: the corrected velocity is taken as intermediate again and the Poisson equation
    // (same matrix) solved for the pressure increment dP that removes its remaining discrete
    // divergence: P2 = P1 + dP, U2 = U1 - dt grad(dP)/rho.
    const auto n = static_cast<long>(particles_.size());
    for (int sweep = 0; sweep < nCorrectors_; ++sweep)
    {
        {
            auto timer = report_.time(Stage::ppeAssembly);
            ppe_->setSource(*neighbours_, particles_, fields_, particles_.u, particles_.w, dt,
                            vector{});
        }
        if (ppe_->divergenceRms() * dt <= correctionTolerance_)
        {
            break;
        }
        {
            auto timer = report_.time(Stage::ppeSolve);
            std::fill(fields_.dp.begin(), fields_.dp.end(), 0.0);
            const auto result = ppe_->solve(fields_.dp, correctorSolverTolerance_);
            if (clampNegativePressure_)
            {
                for (std::size_t i = 0; i < fields_.dp.size(); ++i)
                {
                    fields_.dp[i] = std::max(fields_.dp[i], -particles_.p[i]);
                }
            }
            lastIterations_ += result.iterations;
        }
        auto timer = report_.time(Stage::corrector);
        correctVelocity(fields_.dp, vector{}, dt);
#pragma omp parallel for schedule(static)
        for (long i = 0; i < n; ++i)
        {
            particles_.p[i] += fields_.dp[i];
        }
    }
}

void IsphSolver::updatePositions(scalar dt)
{
    // Eq. 12: r^{n+1} = r^n + dt (U^n + U^{n+1}) / 2 for the fluid.
    const auto n = static_cast<long>(particles_.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        if (particles_.kind[i] == ParticleKind::fluid)
        {
            particles_.x[i] = fields_.xOld[i] + 0.5 * dt * (fields_.uOld[i] + particles_.u[i]);
            particles_.z[i] = fields_.zOld[i] + 0.5 * dt * (fields_.wOld[i] + particles_.w[i]);
        }
    }
    wrapPeriodic();
}

void IsphSolver::step(scalar dt)
{
    if (reorderInterval_ > 0 && stepIndex_ % reorderInterval_ == 0)
    {
        auto timer = report_.time(Stage::neighbours);
        neighbours_->sortByCell(particles_);
        particles_.reorder(neighbours_->cellOrder());
        setViscosity();
    }
    {
        auto timer = report_.time(Stage::neighbours);
        neighbours_->build(particles_);
    }
    {
        auto timer = report_.time(Stage::density);
        computeNumberDensity(*neighbours_, *table_, sigma0_, particles_, fields_.sigma);
    }
    {
        auto timer = report_.time(Stage::predictor);
        predictor(dt);
    }
    {
        auto timer = report_.time(Stage::neighbours);
        neighbours_->build(particles_);
    }
    {
        auto timer = report_.time(Stage::density);
        computeNumberDensity(*neighbours_, *table_, sigma0_, particles_, fields_.sigma);
    }
    {
        auto timer = report_.time(Stage::freeSurface);
        surfaceCount_ = 0;
        if (freeSurface_)
        {
            surfaceCount_ =
                freeSurface_->detect(*neighbours_, particles_, fields_.sigma, fields_.freeSurface,
                                     fields_.surfaceNormalX, fields_.surfaceNormalZ);
            freeSurface_->completeSupport(*neighbours_, particles_, fields_);
        }
    }
    projection(dt);
    incompressibilityCorrection(dt);
    {
        auto timer = report_.time(Stage::corrections);
        if (xsph_)
        {
            xsph_->apply(*neighbours_, particles_, fields_);
        }
        if (collision_)
        {
            collision_->apply(*neighbours_, particles_, fields_);
        }
    }
    {
        auto timer = report_.time(Stage::corrector);
        updatePositions(dt);
    }
    if (shifting_)
    {
        auto timer = report_.time(Stage::corrections);
        shifting_->apply(*neighbours_, particles_, fields_, dt);
        wrapPeriodic();
    }
    if (hasWalls_)
    {
        auto timer = report_.time(Stage::corrections);
        keepOffWalls(*neighbours_, particles_, wallDistance_ * domain_.dp);
    }
    time_ += dt;
    ++stepIndex_;
    checkState();
    report_.step(time_, dt, lastIterations_, lastResidual_, particles_.size(), surfaceCount_);
}

void IsphSolver::checkState() const
{
    const std::size_t n = particles_.size();
    for (std::size_t i = 0; i < n; ++i)
    {
        const bool finite = std::isfinite(particles_.x[i]) && std::isfinite(particles_.z[i]) &&
                            std::isfinite(particles_.u[i]) && std::isfinite(particles_.w[i]) &&
                            std::isfinite(particles_.p[i]);
        const bool inside = domain_.contains(particles_.x[i], particles_.z[i]);
        if (finite && inside)
        {
            continue;
        }
        std::ostringstream message;
        message << "the run blew up at time " << time_ << " (step " << stepIndex_
                << "): " << kindName(particles_.kind[i]) << " particle " << particles_.id[i]
                << " of phase '" << phases_[particles_.phase[i]].name << "' at (" << particles_.x[i]
                << " " << particles_.z[i] << ") with velocity (" << particles_.u[i] << " "
                << particles_.w[i] << ") and pressure " << particles_.p[i] << " "
                << (finite ? "left the domain (constant/domain)" : "is not a number")
                << "; last PPE solve: " << lastIterations_ << " iterations, residual "
                << lastResidual_
                << ". The time folders written so far are intact; lower maxCo or dp, or switch on "
                   "corrections (collision, shifting) in system/isphSolution";
        throw FatalError(message.str());
    }
}

void IsphSolver::write()
{
    auto timer = report_.time(Stage::output);
    const std::string name = case_.timeName(time_);
    std::filesystem::create_directories(case_.path(name));
    for (std::size_t i = 0; i < particles_.size(); ++i)
    {
        surfaceOutput_[i] = fields_.freeSurface[i];
    }
    extrapolateBoundaryPressure(*neighbours_, particles_, g_, particles_.p);
    writeParticles(case_.path(name + "/particles.vtp"), particles_, time_,
                   {{"freeSurface", &surfaceOutput_}, {"numberDensity", &fields_.sigma}});
    writeCollection(case_.root());
    log_ << "Wrote time " << name << std::endl;
}

void IsphSolver::run()
{
    stopRequested = false;
    auto previousInt = std::signal(SIGINT, onSignal);
    auto previousTerm = std::signal(SIGTERM, onSignal);
    const TimeControl& control = case_.time();
    const scalar endTime = control.endTime;
    const scalar eps = 1e-9 * std::max(control.deltaT, 1e-12);
    // The next write time: the first multiple of writeInterval after the start.
    scalar nextWrite =
        control.startTime +
        control.writeInterval *
            (std::floor((time_ - control.startTime) / control.writeInterval + 1e-6) + 1);
    long stepsSinceWrite = 0;
    while (time_ < endTime - eps)
    {
        scalar dt = std::min(nextDeltaT(), endTime - time_);
        if (dt < 1e-6 * control.deltaT && time_ < endTime - 1e-6 * control.deltaT)
        {
            throw FatalError("the run blew up at time " + std::to_string(time_) +
                             ": the time step collapsed to " + std::to_string(dt) +
                             " s (the particle speed diverged); the time folders written so far "
                             "are intact");
        }
        if (control.writeControl == "adjustableRunTime")
        {
            // Reach the next write time in whole steps no larger than dt.
            const scalar remaining = nextWrite - time_;
            const scalar steps = std::ceil(remaining / dt - 1e-9);
            dt = std::min(dt, remaining / std::max(1.0, steps));
        }
        step(dt);
        ++stepsSinceWrite;
        bool writeNow = false;
        if (control.writeControl == "timeStep")
        {
            writeNow = stepsSinceWrite >= static_cast<long>(control.writeInterval);
        }
        else if (time_ >= nextWrite - eps * 1e3)
        {
            writeNow = true;
            while (nextWrite <= time_ + eps * 1e3)
            {
                nextWrite += control.writeInterval;
            }
        }
        if (writeNow || stopRequested || time_ >= endTime - eps)
        {
            write();
            stepsSinceWrite = 0;
        }
        if (stopRequested)
        {
            log_ << "Stopped by signal at time " << time_
                 << "; continue with startFrom latestTime\n";
            break;
        }
    }
    std::signal(SIGINT, previousInt);
    std::signal(SIGTERM, previousTerm);
    report_.summary(particles_.size());
}

} // namespace ISPH
