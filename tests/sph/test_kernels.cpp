// Kernels, lattice and neighbour search of the SPH library on their own (docs/sph.md,
// "Verification"): normalisation and first-moment consistency on a lattice, the integral of
// W over its support by quadrature, the gradient against differences of W, the lists and their
// compaction to the kernel supports against brute force, the lattice mass of a box and a sphere.
#include "Kernel.hpp"
#include "NeighbourList.hpp"
#include "Region.hpp"
#include "SupportList.hpp"

#include "tyrelab/Material.hpp"

#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

using namespace tyrelab;
using namespace tyrelab::sph;

namespace {

struct Moments {
    double sum = 0.0;       // sum_j V_j W_ij
    Mat3 gradient;          // sum_j V_j (x_j - x_i) (x) grad_i W_ij
};

// The sums at the centre of a unit-spacing lattice large enough for the support.
template <class K>
Moments latticeMoments(double h)
{
    Moments m;
    m.gradient.setZero();
    const int n = int(std::ceil(K::support * h)) + 1;
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j)
            for (int k = -n; k <= n; ++k) {
                const Vec3 xj(i, j, k);  // x_i = 0, V_j = 1
                const double r = xj.norm();
                m.sum += K::W(r, h);
                if (r > 0.0) m.gradient += xj * (K::gradientFactor(r, h) * (-xj)).transpose();
            }
    return m;
}

// 4 pi int_0^2h r^2 W dr by Simpson's rule, the continuous normalisation.
template <class K>
double radialIntegral(double h)
{
    const int n = 2000;
    const double b = K::support * h, dr = b / n;
    double s = 0.0;
    for (int k = 0; k <= n; ++k) {
        const double r = k * dr, w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
        s += w * 4.0 * std::numbers::pi * r * r * K::W(r, h);
    }
    return s * dr / 3.0;
}

template <class K>
void checkKernel(const std::string& name)
{
    CAPTURE(name);
    CHECK(radialIntegral<K>(0.7) == doctest::Approx(1.0).epsilon(1e-9));
    // dW/dr by central differences against r * gradientFactor, across both pieces.
    for (double r : {0.1, 0.5, 0.9, 1.1, 1.5, 1.9}) {
        const double h = 1.0, e = 1e-6;
        const double fd = (K::W(r + e, h) - K::W(r - e, h)) / (2 * e);
        CHECK(r * K::gradientFactor(r, h) == doctest::Approx(fd).epsilon(1e-7));
    }
    // On the lattice with H = 1.2 spacing (the default CSLH) and 2.0 spacing.
    for (double h : {1.2, 2.0}) {
        CAPTURE(h);
        const Moments m = latticeMoments<K>(h);
        // H = 1.2 spacing leaves the lattice sums ~2 % off (cubic spline: +0.08 % and -1.8 %;
        // Wendland: +1.7 % and -1.5 %); H = 2 spacing brings both within 0.1 %.
        const double tolerance = h < 1.5 ? 0.02 : 0.001;
        CHECK(std::abs(m.sum - 1.0) < tolerance);
        CHECK((m.gradient - Mat3::Identity()).cwiseAbs().maxCoeff() < tolerance);
        CHECK((m.gradient - m.gradient(0, 0) * Mat3::Identity()).cwiseAbs().maxCoeff() < 1e-12);  // isotropic
        MESSAGE(name << " H = " << h << " spacing: sum V W = " << m.sum << ", sum V (x_j - x_i) grad W = "
                     << m.gradient(0, 0) << " I");
    }
}

Region regionOf(const nlohmann::json& j)
{
    auto root = std::make_shared<const json>(json{{"region", j}});
    return Region(ConfigNode(root, "test.json")["region"]);
}

}  // namespace

TEST_CASE("sph kernels: unit integral, gradient = dW/dr, lattice sums of W and of the first moment")
{
    checkKernel<CubicSpline>("cubic_spline");
    checkKernel<WendlandC2>("wendland_c2");
}

TEST_CASE("sph neighbour lists hold exactly the pairs closer than the cutoff with a larger index, in a fixed order")
{
    std::vector<Vec3> x;
    unsigned seed = 12345;
    auto uniform = [&] {
        seed = seed * 1103515245u + 12345u;
        return double((seed >> 8) & 0xffff) / 65535.0;
    };
    for (int i = 0; i < 600; ++i) x.emplace_back(uniform(), 0.5 * uniform(), 0.3 * uniform());
    const std::size_t real = 400;
    NeighbourList list;
    list.build(x, real, 0.12);
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < real; ++i) {
        std::vector<std::int32_t> brute;
        for (std::size_t j = 0; j < x.size(); ++j)
            if (j > i && (x[j] - x[i]).norm() < 0.12) brute.push_back(std::int32_t(j));
        auto found = list.of(i);
        std::vector<std::int32_t> sorted(found.begin(), found.end());
        std::sort(sorted.begin(), sorted.end());
        CHECK(sorted == brute);
        pairs += brute.size();
    }
    CHECK(list.pairs() == pairs);
    // Padded to whole vectors (as the solver builds them): the same entries, then the index
    // one past the last point.
    NeighbourList padded;
    padded.build(x, real, 0.12, 8);
    for (std::size_t i = 0; i < real; ++i) {
        const auto plain = list.of(i), full = padded.of(i);
        CHECK(full.size() % 8 == 0);
        CHECK(full.size() < plain.size() + 8);
        CHECK(std::equal(plain.begin(), plain.end(), full.begin()));
        for (std::size_t k = plain.size(); k < full.size(); ++k) CHECK(full[k] == std::int32_t(x.size()));
    }
}

namespace {

// Points as the pair records hold them: one array per coordinate and H, with the padding entry
// (far away) after the last point.
struct Points {
    std::vector<double> x, y, z, h;
    explicit Points(const std::vector<Vec3>& p, const std::vector<double>& H)
    {
        for (std::size_t i = 0; i < p.size(); ++i) x.push_back(p[i][0]), y.push_back(p[i][1]), z.push_back(p[i][2]), h.push_back(H[i]);
        x.push_back(1e30), y.push_back(1e30), z.push_back(1e30), h.push_back(1.0);
    }
    PairPoints at() const { return {x.data(), y.data(), z.data(), h.data()}; }
    double distance(std::size_t i, std::size_t j) const { return std::hypot(x[i] - x[j], y[i] - y[j], z[i] - z[j]); }
};

// The entries of list i (of neighbour list `list`) closer than 2 H_ij + margin, in their order.
std::vector<std::int32_t> within(const NeighbourList& list, const Points& p, std::size_t i, double margin)
{
    std::vector<std::int32_t> kept;
    for (const std::int32_t j : list.of(i))
        if (p.distance(i, std::size_t(j)) < (p.h[i] + p.h[std::size_t(j)]) + margin) kept.push_back(j);
    return kept;
}

}  // namespace

TEST_CASE("sph lists compacted to the kernel supports hold exactly the pairs within 2 H_ij + margin until the particles move")
{
    std::vector<Vec3> x;
    std::vector<double> H;
    unsigned seed = 4321;
    auto uniform = [&] {
        seed = seed * 1103515245u + 12345u;
        return double((seed >> 8) & 0xffff) / 65535.0;
    };
    for (int i = 0; i < 700; ++i) {
        x.emplace_back(uniform(), 0.5 * uniform(), 0.3 * uniform());
        H.push_back(0.02 + 0.02 * uniform());
    }
    const std::size_t real = 500;
    const double margin = 0.01, cutoff = 2 * 0.04 + 0.03;
    for (const std::size_t lanes : {std::size_t(8), std::size_t(4)}) {  // the solver's padding and another
        CAPTURE(lanes);
        NeighbourList list;
        list.build(x, real, cutoff, lanes);
        SupportList support;
        const Points p0(x, H);
        CHECK(support.refresh(list, p0.at(), real, 2.0, margin));
        std::size_t kept = 0, entries = 0;
        for (std::size_t i = 0; i < real; ++i) {
            const auto want = within(list, p0, i, margin);
            const auto got = support.of(i);
            REQUIRE(got.size() % lanes == 0);
            CHECK(got.size() < want.size() + lanes);
            CHECK(std::equal(want.begin(), want.end(), got.begin()));
            for (std::size_t k = want.size(); k < got.size(); ++k) CHECK(got[k] == list.padding());
            kept += want.size(), entries += list.of(i).size();
        }
        MESSAGE("lanes " << lanes << ": " << kept << " of " << entries << " list entries within 2 H_ij + margin");
        CHECK(kept < entries);  // the compaction drops something here

        // Moved by up to margin/4 and H grown by up to margin/4 (2 d + 2 dH <= margin): still
        // complete, no compaction; every pair now within 2 H_ij is in the compacted lists.
        std::vector<Vec3> moved = x;
        std::vector<double> grown = H;
        for (std::size_t i = 0; i < x.size(); ++i) {
            moved[i] += 0.25 * margin / std::sqrt(3.0) * Vec3(2 * uniform() - 1, 2 * uniform() - 1, 2 * uniform() - 1);
            grown[i] += 0.25 * margin * uniform();
        }
        const Points p1(moved, grown);
        CHECK_FALSE(support.refresh(list, p1.at(), real, 2.0, margin));
        for (std::size_t i = 0; i < real; ++i) {
            const auto got = support.of(i);
            for (std::size_t j = i + 1; j < x.size(); ++j)
                if (p1.distance(i, j) < p1.h[i] + p1.h[j]) CHECK(std::find(got.begin(), got.end(), std::int32_t(j)) != got.end());
        }
        // One particle moved by a margin: compacted anew, at the new positions.
        moved[7] += Vec3(margin, 0, 0);
        const Points p2(moved, grown);
        CHECK(support.refresh(list, p2.at(), real, 2.0, margin));
        for (std::size_t i = 0; i < real; ++i) {
            const auto want = within(list, p2, i, margin);
            CHECK(std::equal(want.begin(), want.end(), support.of(i).begin()));
        }
    }
}

TEST_CASE("sph lattice: a box is filled exactly, a sphere and a cylinder to their volume")
{
    const Region b = regionOf({{"box", {{"min", {0, 0, 0}}, {"max", {1.0, 0.5, 0.2}}}}});
    CHECK(b.lattice(0.05).size() == 20 * 10 * 4);
    CHECK(b.smallestExtent() == doctest::Approx(0.2));
    const Region s = regionOf({{"sphere", {{"center", {0, 0, 0}}, {"radius", 0.5}}}});
    const double vs = double(s.lattice(0.02).size()) * 0.02 * 0.02 * 0.02;
    CHECK(std::abs(vs / (4.0 / 3.0 * std::numbers::pi * 0.125) - 1.0) < 0.01);
    const Region c = regionOf({{"cylinder", {{"base", {0, 0, 0}}, {"axis", {1, 0, 0}}, {"radius", 0.5}, {"length", 0.5}}}});
    const double vc = double(c.lattice(0.02).size()) * 0.02 * 0.02 * 0.02;
    CHECK(std::abs(vc / (std::numbers::pi * 0.25 * 0.5) - 1.0) < 0.01);
    for (const Vec3& p : c.lattice(0.02)) CHECK(c.contains(p));
}
