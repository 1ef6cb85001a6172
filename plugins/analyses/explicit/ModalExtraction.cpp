#include "ModalExtraction.hpp"

#include "CentralDifference.hpp"
#include "ModelTangent.hpp"

#include "tyrelab/Errors.hpp"
#include "tyrelab/Format.hpp"
#include "tyrelab/numerics/sparse/SparseSymmetric.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>

namespace tyrelab::fe {

namespace {

using numerics::DofMap;
using numerics::SparseSymmetric;
using numerics::SparsityPattern;

// The held dofs and the node frames of sliding contact nodes whose normal is no coordinate axis.
struct Constraints {
    std::vector<bool> held;
    std::map<std::int32_t, Eigen::Matrix3d> frames;  // node -> columns: normal, two tangents
};

const char* componentName(int k)
{
    static const char* names[6] = {"x", "y", "z", "rx", "ry", "rz"};
    return names[k];
}

Constraints constraintsOf(const ExplicitModel& m, const SolverState& s, const Step& step, const ExtractionRequest& r,
                          ExtractedModes& out, const Log& log)
{
    const std::size_t n = m.mesh.nodeCount();
    Constraints c;
    c.held.assign(3 * n, true);
    // Nodes of deformable elements are free unless something holds them.
    for (const auto& part : m.parts)
        if (!part.rigid)
            for (std::int32_t i : part.block.connectivity) std::fill_n(c.held.begin() + 3 * i, 3, false);
    for (const auto& bc : step.constraints)
        for (std::int32_t i : bc.nodes)
            for (int k = 0; k < 3; ++k)
                if (bc.components[k]) c.held[3 * i + k] = true;
    for (std::size_t b = 0; b < m.rigidBodies.size(); ++b) {
        const RigidBody& body = m.rigidBodies[b];
        std::array<bool, 6> held{};
        if (body.rotationAxis) held[4] = held[5] = true;  // the joint
        for (const auto& rc : step.rigidConstraints)
            if (rc.body == static_cast<std::int32_t>(b))
                for (int k = 0; k < 6; ++k) held[k] = held[k] || rc.components[k];
        std::string free;
        for (int k = 0; k < 6; ++k)
            if (!held[k]) free += std::string(free.empty() ? "" : ", ") + (body.rotationAxis && k == 3 ? "spin" : componentName(k));
        if (!free.empty())
            throw InputError("modes '" + r.name + "': rigid body '" + body.name + "' is free in " + free + " in step '" +
                             step.name + "'; an eigen analysis needs rigid bodies held in all six components "
                             "(fixed, or with prescribed velocity)");
        for (std::int32_t i : body.nodes) std::fill_n(c.held.begin() + 3 * i, 3, true);
    }
    if (!r.contactConstraints) return c;
    for (std::size_t k = 0; k < m.contacts.size(); ++k) {
        const Contact& contact = *m.contacts[k].contact;
        if (!contact.reportsConstraints()) {
            out.contactsIgnored.push_back(m.contacts[k].name);
            log.warn("modes '" + r.name + "': contact '" + m.contacts[k].name +
                     "' reports no constraints and is left out of the eigen analysis");
            continue;
        }
        for (const ContactConstraint& cc : contact.constraints(s.contacts[k], s.x)) {
            if (cc.sticking) {
                for (int d = 0; d < 3; ++d) c.held[3 * cc.node + d] = true;
                ++out.stickingNodes;
                continue;
            }
            ++out.slidingNodes;
            const Eigen::Vector3d normal = Eigen::Vector3d(cc.normal.data()).normalized();
            Eigen::Index axis = 0;
            if (normal.cwiseAbs().maxCoeff(&axis) > 1.0 - 1e-12) {
                c.held[3 * cc.node + axis] = true;
                continue;
            }
            Eigen::Matrix3d frame;
            frame.col(0) = normal;
            frame.col(1) = normal.unitOrthogonal();
            frame.col(2) = normal.cross(frame.col(1));
            c.frames[cc.node] = frame;
            c.held[3 * cc.node] = true;  // local component 0: the normal
        }
    }
    return c;
}

// Rotates an element matrix (dofs node-major, `nodes` its nodes) into the node frames:
// A <- T^T A T with T = blockdiag(R_a), R_a the frame of node a (identity elsewhere).
void rotateIntoFrames(const Constraints& c, std::span<const std::int32_t> nodes, Eigen::MatrixXd& a)
{
    if (c.frames.empty()) return;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const auto f = c.frames.find(nodes[i]);
        if (f == c.frames.end()) continue;
        const auto k = static_cast<Eigen::Index>(3 * i);
        a.middleCols(k, 3) = (a.middleCols(k, 3) * f->second).eval();
        a.middleRows(k, 3) = (f->second.transpose() * a.middleRows(k, 3)).eval();
    }
}

}  // namespace

ExtractedModes extractModes(const ExplicitModel& m, const SolverState& s, const Step& step,
                            const std::vector<ActivePressure>& pressures, const ExtractionRequest& r, const Log& log)
{
    const auto wall0 = std::chrono::steady_clock::now();
    ExtractedModes out;
    out.name = r.name;
    out.time = s.time;
    const Constraints c = constraintsOf(m, s, step, r, out, log);
    auto dofMap = std::make_shared<const DofMap>(DofMap::eliminating(c.held));
    out.freeDofs = dofMap->reducedSize();
    out.heldDofs = dofMap->fullSize() - out.freeDofs;
    if (out.freeDofs <= r.modes)
        throw InputError("modes '" + r.name + "': " + std::to_string(r.modes) + " modes asked of a model with " +
                         std::to_string(out.freeDofs) + " free degrees of freedom");

    // One pattern for K and M: the elements of the deformable parts, then the pressure faces.
    const bool loadStiffness = r.loadStiffness != PressureStiffness::Off;
    std::vector<const PressureLoad*> faces;
    if (loadStiffness)
        for (const auto& p : pressures) faces.push_back(p.load);
    auto pattern = std::make_shared<const SparsityPattern>(modelElementDofs(m, faces), dofMap, SparsityPattern::Storage::Upper);
    SparseSymmetric k(pattern), mass(pattern);

    Eigen::MatrixXd ke, me;
    forEachElementTangent(m, s.x, s.blocks, r.fullyIntegrated, r.geometricStiffness,
                          [&](int entry, std::span<const std::int32_t> nodes, const auto& matrix) {
                              // The symmetric solver reads one triangle: a rate law's exact tangent
                              // (its Jaumann-to-Truesdell stress terms) enters by its symmetric part.
                              ke = 0.5 * (matrix + matrix.transpose());
                              rotateIntoFrames(c, nodes, ke);
                              k.addElement(entry, ke);
                          });
    // The mass of the same elements, in the same order.
    int entry = 0;
    std::vector<double> masses;
    for (const Part& part : m.parts) {
        if (part.rigid) continue;
        const ElementFormulation& element = r.fullyIntegrated && part.eigenFormulation ? *part.eigenFormulation
                                                                                      : *part.formulation;
        const ElementBlock& block = part.block;
        const auto nodesPer = static_cast<std::size_t>(block.nodesPerElement());
        const auto dofs = static_cast<Eigen::Index>(3 * nodesPer);
        const double density = part.material->density();
        const std::size_t perElement = r.lumpedMass ? nodesPer : nodesPer * nodesPer;
        masses.resize(block.size() * perElement);
        if (r.lumpedMass) element.lumpedMass(block, m.mesh.coordinates, density, masses);
        else element.consistentMass(block, m.mesh.coordinates, density, masses);
        for (std::size_t e = 0; e < block.size(); ++e, ++entry) {
            me.setZero(dofs, dofs);
            const double* mm = masses.data() + e * perElement;
            for (std::size_t a = 0; a < nodesPer; ++a)
                for (std::size_t b = 0; b < nodesPer; ++b) {
                    const double v = r.lumpedMass ? (a == b ? mm[a] : 0.0) : mm[a * nodesPer + b];
                    for (Eigen::Index i = 0; i < 3; ++i) me(static_cast<Eigen::Index>(3 * a) + i, static_cast<Eigen::Index>(3 * b) + i) = v;
                }
            rotateIntoFrames(c, block.nodes(e), me);
            mass.addElement(entry, me);
        }
    }
    if (loadStiffness)
        for (const auto& p : pressures) {
            std::vector<double> faceMatrices(p.load->faces.size() * 144);
            followerPressureStiffness(p.load->faces, s.x, p.value, r.loadStiffness, faceMatrices);
            for (std::size_t f = 0; f < p.load->faces.size(); ++f, ++entry) {
                ke = Eigen::Map<const Eigen::Matrix<double, 12, 12, Eigen::RowMajor>>(faceMatrices.data() + 144 * f);
                // The symmetric eigen solver reads one triangle: the unsymmetric derivative
                // enters by its symmetric part.
                ke = (0.5 * (ke + ke.transpose())).eval();
                rotateIntoFrames(c, p.load->faces[f], ke);
                k.addElement(entry, ke);
            }
        }
    out.assemblySeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

    numerics::EigenOptions options;
    options.modes = r.modes;
    options.sturm_check = r.sturmCheck;
    if (r.shiftHz) {
        options.target = numerics::EigenOptions::Target::NearestShift;
        options.shift = std::pow(2.0 * std::numbers::pi * *r.shiftHz, 2);
    }
    numerics::EigenModes modes = numerics::GeneralizedEigen(options).solve(k, mass);
    out.frequencyHz = modes.frequency_hz;
    out.omega = modes.omega;
    out.info = modes.info;
    out.shapes = dofMap->expandColumns(modes.vectors);
    for (const auto& [node, frame] : c.frames)
        for (Eigen::Index j = 0; j < out.shapes.cols(); ++j) {
            auto u = out.shapes.col(j).segment<3>(3 * node);
            u = (frame * u).eval();
        }

    // Labels over the requested nodes, or all nodes of deformable parts, with the run's
    // lumped masses as weights.
    std::vector<std::int32_t> nodes = r.labels.nodes;
    if (nodes.empty()) {
        std::vector<char> used(m.mesh.nodeCount(), 0);
        for (const auto& part : m.parts)
            if (!part.rigid)
                for (std::int32_t i : part.block.connectivity) used[i] = 1;
        for (std::size_t i = 0; i < used.size(); ++i)
            if (used[i]) nodes.push_back(static_cast<std::int32_t>(i));
    }
    for (Eigen::Index j = 0; j < out.shapes.cols(); ++j)
        out.labels.push_back(labelMode(s.x, s.mass, nodes, out.shapes.col(j), r.labels));
    out.pairs = findPairs(out.frequencyHz, out.labels, r.labels);
    return out;
}

}  // namespace tyrelab::fe
