// EnergyModel: the issue's hand-built sawtooth and the pinned rules of each term.
#define BOOST_TEST_MODULE energy_model
#include <boost/test/unit_test.hpp>
#include "ompl_glider/model/EnergyModel.hpp"

#include <cmath>

using namespace ompl::glider;

namespace
{
    constexpr double kPi = 3.14159265358979323846;

    bool matchesDigits(double value, double expected, int decimals)
    {
        return std::abs(value - expected) <= 0.5 * std::pow(10.0, -decimals);
    }
}  // namespace

BOOST_AUTO_TEST_CASE(two_segment_sawtooth_of_issue_4)
{
    // One sawtooth cycle over 1 km (thesis 4.4.1): dive from the surface to z_min = 37.065 m at x = 500 m, pump
    // there, climb back to the surface at x = 1000 m; from and back to gamma = -0.2 rad with full ballast. The
    // glide angle is atan(37.065 / 500), i.e. the "4.24 deg" of the issue to the digits it gives.
    const GliderModel model;
    EnergyCoefficients coefficients;
    coefficients.hotelW = 0.0;
    const EnergyModel energy(model, coefficients);
    const double mbMax = model.params().mbMax;
    const double zMin = 37.065;
    const double gamma = std::atan(zMin / 500.0);
    BOOST_TEST(matchesDigits(gamma * 180.0 / kPi, 4.24, 2));

    const Attitude node0{-0.2, 0.0, mbMax};
    const Attitude dive{-gamma, 0.0, mbMax};
    const Attitude climb{gamma, 0.0, 0.0};
    const Attitude node2{-0.2, 0.0, mbMax};
    // The bottom node keeps the dive's attitude; pumping out happens on leaving it, at its depth.
    EnergyBreakdown total = energy.edge(node0, dive, dive, 0.0, zMin, 1000.0);
    total += energy.edge(dive, climb, node2, zMin, 0.0, 1000.0);

    BOOST_TEST(matchesDigits(total.buoyancy, 727.2153, 4));
    BOOST_TEST(matchesDigits(total.movingMass, 0.41053, 5));
    BOOST_TEST(total.heading == 0.0);
    BOOST_TEST(total.hotel == 0.0);
    BOOST_TEST(total.total() == total.buoyancy + total.movingMass);
    // The buoyancy term is eta_pump g z (m_a - m_b) computed by hand.
    BOOST_TEST(std::abs(total.buoyancy - 9.81 * zMin * mbMax) <= 1e-9);
}

BOOST_AUTO_TEST_CASE(filling_is_free_and_pumping_scales_with_depth)
{
    const GliderModel model;
    EnergyCoefficients coefficients;
    coefficients.etaPump = 0.7;
    const EnergyModel energy(model, coefficients);
    const double mbMax = model.params().mbMax;
    const Attitude diving{-0.3, 1.0, mbMax};
    const Attitude climbing{0.3, 1.0, 0.0};
    BOOST_TEST(energy.transition(climbing, diving, 200.0).buoyancy == 0.0);
    BOOST_TEST(std::abs(energy.transition(diving, climbing, 200.0).buoyancy - 0.7 * 9.81 * 200.0 * mbMax) <= 1e-9);
    BOOST_TEST(energy.transition(diving, climbing, 0.0).buoyancy == 0.0);
    BOOST_TEST(energy.transition(diving, diving, 300.0).total() == 0.0);
}

BOOST_AUTO_TEST_CASE(moving_mass_and_heading_terms)
{
    const GliderModel model;
    EnergyCoefficients coefficients;
    coefficients.etaMass = 3.0;
    coefficients.etaHeading = 2.0;
    const EnergyModel energy(model, coefficients);
    const double mbMax = model.params().mbMax;
    const Attitude a{-0.2, 3.0, mbMax};
    const Attitude b{-0.5, -3.0, mbMax};
    const EnergyBreakdown e = energy.transition(a, b, 50.0);
    const double dx = *model.movingMassPosition(-0.5, mbMax) - *model.movingMassPosition(-0.2, mbMax);
    BOOST_TEST(std::abs(e.movingMass - 3.0 * model.params().mBar * std::abs(dx)) <= 1e-15);
    // The heading change from 3 rad to -3 rad is 2 pi - 6 rad the short way round, not 6 rad.
    BOOST_TEST(std::abs(e.heading - 2.0 * (2.0 * kPi - 6.0)) <= 1e-12);
    BOOST_TEST(e.buoyancy == 0.0);
    BOOST_TEST(energy.hotel(250.0).hotel == 250.0);
    BOOST_TEST(energy.hotel(250.0).total() == 250.0);
}

BOOST_AUTO_TEST_CASE(edge_is_the_chain_of_its_parts)
{
    const GliderModel model;
    const EnergyModel energy(model);
    const double mbMax = model.params().mbMax;
    const Attitude from{0.4, 0.1, 0.0};
    const Attitude trim{-0.3, 0.6, mbMax};
    const Attitude to{0.25, 0.2, 0.0};
    const EnergyBreakdown e = energy.edge(from, trim, to, 10.0, 80.0, 400.0);
    const EnergyBreakdown first = energy.transition(from, trim, 10.0);
    const EnergyBreakdown second = energy.transition(trim, to, 80.0);
    BOOST_TEST(e.buoyancy == first.buoyancy + second.buoyancy);
    BOOST_TEST(std::abs(e.buoyancy - 9.81 * 80.0 * mbMax) <= 1e-9);  // pumped out at the to-node's depth
    BOOST_TEST(e.movingMass == first.movingMass + second.movingMass);
    BOOST_TEST(std::abs(e.heading - 0.9) <= 1e-12);
    BOOST_TEST(e.hotel == 400.0);
}

BOOST_AUTO_TEST_CASE(wrap_angle_range)
{
    BOOST_TEST(wrapAngle(kPi) == kPi);
    BOOST_TEST(wrapAngle(-kPi) == kPi);
    BOOST_TEST(std::abs(wrapAngle(3.0 * kPi) - kPi) <= 1e-12);
    BOOST_TEST(std::abs(wrapAngle(7.0) - (7.0 - 2.0 * kPi)) <= 1e-12);
    BOOST_TEST(std::abs(wrapAngle(-7.0) - (2.0 * kPi - 7.0)) <= 1e-12);
    BOOST_TEST(wrapAngle(0.25) == 0.25);
}

BOOST_AUTO_TEST_CASE(bad_inputs_are_rejected)
{
    const GliderModel model;
    EnergyCoefficients negative;
    negative.etaMass = -1.0;
    BOOST_CHECK_THROW(EnergyModel(model, negative), std::invalid_argument);
    const EnergyModel energy(model);
    // gamma = 0 has no moving-mass position: an error, never a NaN cost.
    BOOST_CHECK_THROW(energy.transition({0.0, 0.0, 0.0}, {0.3, 0.0, 0.0}, 5.0), std::invalid_argument);
}
