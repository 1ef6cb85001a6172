#include "SectionUpdate.hpp"

#include "tyrelab/Cayley.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <vector>

namespace tyrelab::elements::shells {

namespace {

using RowMap = Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>;

struct Scratch {
    std::vector<Mat3> F, L;
    std::vector<Vec6> stress, saved;
    std::vector<double> history, savedHistory;
    std::vector<std::size_t> stressIndex, dataIndex, historyIndex;
    std::vector<double> perDtC33;  // 1 / (dt C33) of each point, for the plane-stress corrections

    void reserve(std::size_t points, std::size_t historyValues)
    {
        if (F.size() < points) {
            for (auto* v : {&F, &L}) v->resize(points);
            for (auto* v : {&stress, &saved}) v->resize(points);
            for (auto* v : {&stressIndex, &dataIndex, &historyIndex}) v->resize(points);
            perDtC33.resize(points);
        }
        if (history.size() < historyValues) {
            history.resize(historyValues);
            savedHistory.resize(historyValues);
        }
    }
};

Scratch& scratch()
{
    static thread_local Scratch s;
    return s;
}

// F <- cay(h d) F0, h = dt / 2.
Mat3 advance(const Mat3& d, double h, const Mat3& F0)
{
    return cayley(h * d) * F0;
}

}  // namespace

SectionLayout::SectionLayout(const ShellFormulation& s, const Material& m)
    : shell(s), part(m), stiffness(s.stiffness(m))
{
    for (int t = 0; t <= s.section().points(); ++t) historyOffset[t] = s.historyOffset(m, t);
    historyColumn = historyOffset[s.section().points()];
}

void updateSection(const fe::BlockStep& step, const SectionLayout& layout, std::size_t first, int count,
                   ChunkSection& chunk)
{
    const ShellSection& section = layout.shell.section();
    const int nz = section.points(), inPlane = layout.shell.inPlanePoints();
    const auto P = static_cast<std::size_t>(inPlane * nz);
    const auto D = static_cast<std::size_t>(layout.shell.elementDataSize());
    const double dt = step.dt, h = 0.5 * dt;
    const SectionStiffness& s = layout.stiffness;
    Scratch& w = scratch();
    chunk.waveRatio = 1.0;
    const auto& groups = section.groups();
    for (std::size_t g = 0; g < groups.size(); ++g) {
        const Material& material = section.material(groups[g].material, layout.part);
        const std::size_t hs = material.historySize();
        const std::size_t points = static_cast<std::size_t>(count * inPlane) * groups[g].points.size();
        w.reserve(points, points * hs);
        // Predictor: the rates in ply axes with the thickness rate of plane stress.
        // Thickness point by thickness point, so that the group's first point of every element
        // of the chunk comes first in the batch (the wave speed is sampled there).
        std::size_t i = 0;
        for (int t : groups[g].points) {
            const ThicknessPoint& pt = section.point(t);
            const Vec6& row = s.thicknessRow[static_cast<std::size_t>(t)];
            // Plane stress: d33 = -(row . d + sigma33 / dt) / C33, the divisions taken once per point of the section.
            const double perC33 = 1.0 / row[2], perDtC33 = dt > 0.0 ? perC33 / dt : 0.0;
            for (int c = 0; c < count; ++c) {
                const std::size_t e = first + static_cast<std::size_t>(c);
                double* data = step.state.elementData.data() + e * D;
                const double cp = data[ShellFormulation::kCos], sp = data[ShellFormulation::kSin];
                for (int k = 0; k < inPlane; ++k) {
                    const double* r = chunk.rate[c][k];
                    const std::size_t q = static_cast<std::size_t>(k * nz + t);
                    const double d11 = r[0] + pt.z * r[3], d22 = r[1] + pt.z * r[4], d12 = 0.5 * (r[2] + pt.z * r[5]);
                    const double d13 = 0.5 * r[6], d23 = 0.5 * r[7];
                    const double cf = cp * pt.cosAngle - sp * pt.sinAngle, sf = sp * pt.cosAngle + cp * pt.sinAngle;
                    Mat3 d;
                    d(0, 0) = cf * cf * d11 + sf * sf * d22 + 2.0 * cf * sf * d12;
                    d(1, 1) = sf * sf * d11 + cf * cf * d22 - 2.0 * cf * sf * d12;
                    d(0, 1) = d(1, 0) = cf * sf * (d22 - d11) + (cf * cf - sf * sf) * d12;
                    d(0, 2) = d(2, 0) = cf * d13 + sf * d23;
                    d(1, 2) = d(2, 1) = -sf * d13 + cf * d23;
                    const std::size_t si = e * P + q;
                    const Vec6& sigma = step.state.stress[si];
                    d(2, 2) = dt > 0.0 ? -(row[0] * d(0, 0) + row[1] * d(1, 1) +
                                           2.0 * (row[3] * d(0, 1) + row[4] * d(1, 2) + row[5] * d(2, 0))) *
                                                 perC33 -
                                             sigma[2] * perDtC33
                                       : 0.0;
                    w.stressIndex[i] = si;
                    w.dataIndex[i] = e * D + ShellFormulation::kHeader + 9 * q;
                    w.historyIndex[i] = (e * static_cast<std::size_t>(inPlane) + static_cast<std::size_t>(k)) *
                                            layout.historyColumn +
                                        layout.historyOffset[t];
                    w.perDtC33[i] = perDtC33;
                    w.L[i] = d;
                    w.F[i] = advance(d, h, RowMap(data + ShellFormulation::kHeader + 9 * q));
                    w.stress[i] = sigma;
                    for (std::size_t v = 0; v < hs; ++v) w.history[i * hs + v] = step.state.history[w.historyIndex[i] + v];
                    ++i;
                }
            }
        }
        const MaterialBatch batch{.dt = dt,
                                  .F = std::span<const Mat3>(w.F.data(), points),
                                  .velocityGradient = std::span<const Mat3>(w.L.data(), points),
                                  .stress = std::span(w.stress.data(), points),
                                  .history = std::span(w.history.data(), points * hs)};
        const int iterations = dt > 0.0 ? section.planeStressIterations() : 0;
        if (iterations > 0) {
            std::copy_n(w.stress.begin(), points, w.saved.begin());
            std::copy_n(w.history.begin(), points * hs, w.savedHistory.begin());
        }
        material.updateStress(batch);
        for (int it = 0; it < iterations; ++it) {
            for (std::size_t j = 0; j < points; ++j) {
                w.L[j](2, 2) -= w.stress[j][2] * w.perDtC33[j];
                w.F[j] = advance(w.L[j], h, RowMap(step.state.elementData.data() + w.dataIndex[j]));
            }
            std::copy_n(w.saved.begin(), points, w.stress.begin());
            std::copy_n(w.savedHistory.begin(), points * hs, w.history.begin());
            material.updateStress(batch);
        }
        // The current wave speed relative to the reference one, sampled at the group's first
        // thickness point of each element (a call over all points costs as much as the update
        // for the orthotropic law).
        const std::size_t sampled = static_cast<std::size_t>(count * inPlane);
        const MaterialBatch sample{.dt = dt,
                                   .F = batch.F.first(sampled),
                                   .velocityGradient = batch.velocityGradient.first(sampled),
                                   .stress = batch.stress.first(sampled),
                                   .history = batch.history.first(sampled * hs)};
        chunk.waveRatio = std::max(chunk.waveRatio, material.waveSpeed(sample) / s.groupWaveSpeed[g]);
        for (std::size_t j = 0; j < points; ++j) {
            step.state.stress[w.stressIndex[j]] = w.stress[j];
            RowMap(step.state.elementData.data() + w.dataIndex[j]) = w.F[j];
            for (std::size_t v = 0; v < hs; ++v) step.state.history[w.historyIndex[j] + v] = w.history[j * hs + v];
        }
    }
    // Resultants of the ply-axes stresses turned back to the element frame.
    for (int c = 0; c < count; ++c) {
        const std::size_t e = first + static_cast<std::size_t>(c);
        const double* data = step.state.elementData.data() + e * D;
        const double cp = data[ShellFormulation::kCos], sp = data[ShellFormulation::kSin];
        for (int k = 0; k < inPlane; ++k) {
            double* n = chunk.resultant[c][k];
            std::fill(n, n + 8, 0.0);
            for (int t = 0; t < nz; ++t) {
                const ThicknessPoint& pt = section.point(t);
                const Vec6& sg = step.state.stress[e * P + static_cast<std::size_t>(k * nz + t)];
                const double cf = cp * pt.cosAngle - sp * pt.sinAngle, sf = sp * pt.cosAngle + cp * pt.sinAngle;
                const double s11 = cf * cf * sg[0] + sf * sf * sg[1] - 2.0 * cf * sf * sg[3];
                const double s22 = sf * sf * sg[0] + cf * cf * sg[1] + 2.0 * cf * sf * sg[3];
                const double s12 = cf * sf * (sg[0] - sg[1]) + (cf * cf - sf * sf) * sg[3];
                const double s13 = cf * sg[5] - sf * sg[4], s23 = sf * sg[5] + cf * sg[4];
                const double wz = pt.weight * pt.z;
                n[0] += pt.weight * s11;
                n[1] += pt.weight * s22;
                n[2] += pt.weight * s12;
                n[3] += wz * s11;
                n[4] += wz * s22;
                n[5] += wz * s12;
                n[6] += pt.weight * s13;
                n[7] += pt.weight * s23;
            }
            // Shear correction in the section's (material) axes.
            const double a = cp * n[6] + sp * n[7], b = -sp * n[6] + cp * n[7];
            const double ka = s.shearFactor[0] * a, kb = s.shearFactor[1] * b;
            n[6] = cp * ka - sp * kb;
            n[7] = sp * ka + cp * kb;
        }
    }
}

}  // namespace tyrelab::elements::shells
