// The spatial co-rotational beam element (fem/corotational_beam_3d.h): its B matrix against
// differences of its deformations, invariance under rigid motions, equality with the planar
// element in the plane, and statics against published large-deflection solutions (the 45-degree
// bend of Bathe and Bolourchi, and the planar elastica turned into a skew plane).
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "common/skew.h"
#include "fem/corotational_beam.h"
#include "fem/corotational_beam_3d.h"

namespace flexstress::fem {
namespace {

Eigen::Matrix3d Exp(const Eigen::Vector3d& w) {
  const double a = w.norm();
  return a == 0 ? Eigen::Matrix3d::Identity() : Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

SpatialCorotationalElement SkewElement() {
  SpatialCorotationalElement e;
  e.node_a = 0;
  e.node_b = 1;
  e.length_m = 0.7;
  e.EA_N = 2e6;
  e.GJ_Nm2 = 300;
  e.EIy_Nm2 = 500;
  e.EIz_Nm2 = 800;
  // Node frames at rest differ from each other and from the element axes.
  const Eigen::Matrix3d axes = Exp({0.3, -0.7, 1.1});
  e.axes_in_a = Exp({0.2, 0.1, -0.4}).transpose() * axes;
  e.axes_in_b = Exp({-1.0, 0.5, 0.3}).transpose() * axes;
  return e;
}

// Node poses of SkewElement moved rigidly by (R, t) and deformed by `strain` (rotations of the
// nodes relative to their rest frames and a node b offset).
void Poses(const SpatialCorotationalElement& e, const Eigen::Matrix3d& R, const Eigen::Vector3d& t, double strain,
           NodePose& a, NodePose& b) {
  const Eigen::Matrix3d axes = Exp({0.3, -0.7, 1.1});
  a.x = t;
  a.R = R * Exp(strain * Eigen::Vector3d(0.5, -0.2, 0.3)) * axes * e.axes_in_a.transpose();
  b.x = t + R * (e.length_m * axes.col(0) + strain * Eigen::Vector3d(0.01, 0.05, -0.03));
  b.R = R * Exp(strain * Eigen::Vector3d(-0.4, 0.6, 0.1)) * axes * e.axes_in_b.transpose();
}

TEST(SpatialCorotationalBeam, BMatchesDifferencesOfTheDeformations) {
  const SpatialCorotationalElement e = SkewElement();
  for (const double strain : {0.0, 0.05, 0.3}) {
    NodePose a, b;
    Poses(e, Exp({2.0, -1.0, 2.5}), {1, 2, 3}, strain, a, b);  // a large rigid rotation on top
    const SpatialDeformation d0 = Deform(e, a, b);
    Eigen::Matrix<double, 7, 12> fd;
    const double h = 1e-6;
    for (int k = 0; k < 12; ++k) {
      NodePose ap = a, am = a, bp = b, bm = b;
      Eigen::Vector3d u = Eigen::Vector3d::Zero();
      u[k % 3] = h;
      NodePose& p = k < 6 ? ap : bp;
      NodePose& m = k < 6 ? am : bm;
      if (k % 6 < 3) {
        p.x += u;
        m.x -= u;
      } else {
        p.R = Exp(u) * p.R;
        m.R = Exp(-u) * m.R;
      }
      fd.col(k) = (Deform(e, ap, bp).d - Deform(e, am, bm).d) / (2 * h);
    }
    const double err = (fd - d0.B).cwiseAbs().maxCoeff() / d0.B.cwiseAbs().maxCoeff();
    std::printf("strain %.2f: |B - differences| / |B| = %.2e, |d| = %.3f\n", strain, err, d0.d.norm());
    EXPECT_LT(err, 1e-8);
    if (strain == 0.0) {
      EXPECT_LT(d0.d.norm(), 1e-13);  // at rest in any rigid position
    }
  }
}

TEST(SpatialCorotationalBeam, DeformationIsInvariantUnderRigidMotions) {
  const SpatialCorotationalElement e = SkewElement();
  NodePose a0, b0, a1, b1;
  Poses(e, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 0.2, a0, b0);
  Poses(e, Exp({-2.9, 0.4, 1.3}), {-5, 0.3, 7}, 0.2, a1, b1);
  const auto d0 = Deform(e, a0, b0).d, d1 = Deform(e, a1, b1).d;
  EXPECT_LT((d0 - d1).cwiseAbs().maxCoeff(), 1e-13);
  // A rigid velocity (translation plus a spin about any point) has no deformation rate.
  const SpatialDeformation d = Deform(e, a1, b1);
  const Eigen::Vector3d w(0.3, -2, 1), v(4, 5, -1), c(1, 1, 1);
  Eigen::Matrix<double, 12, 1> rigid;
  rigid << v + w.cross(a1.x - c), w, v + w.cross(b1.x - c), w;
  EXPECT_LT((d.B * rigid).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(SpatialCorotationalBeam, EqualsThePlanarElementInThePlane) {
  CorotationalElement p;
  p.node_a = 0;
  p.node_b = 1;
  p.length_m = 0.6;
  p.alpha_a = 0.4;
  p.alpha_b = -0.2;
  p.EA_N = 3e6;
  p.EI_Nm2 = 700;
  SpatialCorotationalElement s;
  s.length_m = p.length_m;
  s.EA_N = p.EA_N;
  s.EIz_Nm2 = p.EI_Nm2;
  s.EIy_Nm2 = 200;
  s.GJ_Nm2 = 100;
  s.axes_in_a = Exp({0, 0, p.alpha_a});  // element x at angle alpha in the node frame, z out of plane
  s.axes_in_b = Exp({0, 0, p.alpha_b});
  ElementCoordinates q;
  q << 0.1, -0.2, 1.3, 0.1 + 0.62 * std::cos(1.75), -0.2 + 0.62 * std::sin(1.75), 1.95;
  const ElementDeformation dp = Deform(p, q);
  NodePose a, b;
  a.x << q[0], q[1], 0;
  a.R = Exp({0, 0, q[2]});
  b.x << q[3], q[4], 0;
  b.R = Exp({0, 0, q[5]});
  const SpatialDeformation ds = Deform(s, a, b);
  EXPECT_NEAR(ds.d[0], dp.stretch_m, 1e-15);
  EXPECT_NEAR(ds.d[3], dp.theta_a, 1e-14);
  EXPECT_NEAR(ds.d[6], dp.theta_b, 1e-14);
  for (int k : {1, 2, 4, 5}) EXPECT_NEAR(ds.d[k], 0.0, 1e-15);
  // Forces on (x, y, rotation about z) of each node.
  const Eigen::Matrix<double, 12, 1> fs = ds.B.transpose() * (LocalStiffness(s) * ds.d);
  const ElementCoordinates fp = ElementForce(p, 0.0, q, ElementCoordinates::Zero());
  const int map[6] = {0, 1, 5, 6, 7, 11};
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(fs[map[k]], fp[k], 1e-9 * fp.cwiseAbs().maxCoeff()) << k;
  for (int k : {2, 3, 4, 8, 9, 10}) EXPECT_NEAR(fs[k], 0.0, 1e-9 * fp.cwiseAbs().maxCoeff()) << k;
  // Resultants agree with the planar ones.
  const auto rs = EndResultants(s, a, b);
  const auto rp = EndResultants(p, q);
  EXPECT_LT((rs - rp).cwiseAbs().maxCoeff(), 1e-9 * rp.cwiseAbs().maxCoeff());
}

// A chain of spatial elements and a load-stepped Newton solve of its statics, with node
// increments (displacement, inertial spin) applied multiplicatively to the rotations.
struct SpatialChain {
  std::vector<SpatialCorotationalElement> elements;
  std::vector<NodePose> rest;

  Eigen::VectorXd Internal(const std::vector<NodePose>& x) const {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(6 * static_cast<long>(x.size()));
    for (const auto& e : elements) {
      const SpatialDeformation d = Deform(e, x[static_cast<size_t>(e.node_a)], x[static_cast<size_t>(e.node_b)]);
      const Eigen::Matrix<double, 12, 1> fe = d.B.transpose() * (LocalStiffness(e) * d.d);
      f.segment<6>(6 * e.node_a) += fe.head<6>();
      f.segment<6>(6 * e.node_b) += fe.tail<6>();
    }
    return f;
  }
  static void Move(std::vector<NodePose>& x, int k, double h) {
    NodePose& n = x[static_cast<size_t>(k / 6)];
    Eigen::Vector3d u = Eigen::Vector3d::Zero();
    u[k % 3] = h;
    if (k % 6 < 3) n.x += u;
    else n.R = Exp(u) * n.R;
  }
  // Node 0 clamped; F (6 per node: force, moment) applied in `steps` equal steps.
  std::vector<NodePose> Solve(const Eigen::VectorXd& F, int steps) const {
    std::vector<NodePose> x = rest;
    const long n = 6 * static_cast<long>(x.size()) - 6;
    for (int s = 1; s <= steps; ++s) {
      const Eigen::VectorXd Fs = F * s / steps;
      for (int it = 0; it < 60; ++it) {
        const Eigen::VectorXd r = (Internal(x) - Fs).tail(n);
        if (r.cwiseAbs().maxCoeff() < 1e-9 * F.cwiseAbs().maxCoeff()) break;
        Eigen::MatrixXd K(n, n);
        for (long j = 0; j < n; ++j) {
          std::vector<NodePose> xp = x, xm = x;
          Move(xp, static_cast<int>(j + 6), 1e-6);
          Move(xm, static_cast<int>(j + 6), -1e-6);
          K.col(j) = (Internal(xp) - Internal(xm)).tail(n) / 2e-6;
        }
        const Eigen::VectorXd dx = K.lu().solve(-r);
        for (long j = 0; j < n; ++j) {
          const long k = j + 6;
          NodePose& node = x[static_cast<size_t>(k / 6)];
          if (k % 6 == 0) node.x += dx.segment<3>(j);
          if (k % 6 == 3) node.R = Exp(dx.segment<3>(j)) * node.R;
        }
      }
    }
    return x;
  }
};

// Bathe and Bolourchi (1979): a 45-degree bend of radius 100 in the x-y plane, clamped at the
// origin with its tangent along x, unit square section (E = 1e7, G = E/2, A = 1, I = 1/12,
// J = 1/6), loaded at the tip by 600 along z. Tip positions published for 8 elements: Bathe and
// Bolourchi (47.2, 15.9, 53.4) and Simo and Vu-Quoc 1986 (47.23, 15.79, 53.37); other published
// co-rotational and geometrically exact solutions scatter by a few tenths in y. The check allows
// 0.4 about Simo and Vu-Quoc in each coordinate.
TEST(SpatialCorotationalBeam, FortyFiveDegreeBendAgainstPublishedSolutions) {
  for (const int n : {8, 16}) {
    SpatialChain c;
    const double R = 100;
    for (int i = 0; i <= n; ++i) {
      const double phi = M_PI / 4 * i / n;
      NodePose p;
      p.x << R * std::sin(phi), R * (1 - std::cos(phi)), 0;
      c.rest.push_back(p);
    }
    for (int k = 0; k < n; ++k) {
      SpatialCorotationalElement e;
      e.node_a = k;
      e.node_b = k + 1;
      const Eigen::Vector3d d = c.rest[static_cast<size_t>(k + 1)].x - c.rest[static_cast<size_t>(k)].x;
      e.length_m = d.norm();
      Eigen::Matrix3d axes;
      axes.col(0) = d / d.norm();
      axes.col(2) = Eigen::Vector3d::UnitZ();
      axes.col(1) = axes.col(2).cross(axes.col(0));
      e.axes_in_a = e.axes_in_b = axes;  // node frames at rest: inertial
      e.EA_N = 1e7;
      e.GJ_Nm2 = 0.5e7 / 6;
      e.EIy_Nm2 = e.EIz_Nm2 = 1e7 / 12;
      c.elements.push_back(e);
    }
    Eigen::VectorXd F = Eigen::VectorXd::Zero(6 * (n + 1));
    F[6 * n + 2] = 600;
    const std::vector<NodePose> x = c.Solve(F, 30);
    const Eigen::Vector3d tip = x.back().x;
    std::printf("45-degree bend, %2d elements: tip (%.3f, %.3f, %.3f)\n", n, tip.x(), tip.y(), tip.z());
    EXPECT_NEAR(tip.x(), 47.23, 0.4);
    EXPECT_NEAR(tip.y(), 15.79, 0.4);
    EXPECT_NEAR(tip.z(), 53.37, 0.4);
  }
}

// The planar elastica of corotational_beam_test (alpha = P L^2 / EI = 2: tip deflection 0.49346 L,
// tip x 0.83936 L, Mattiasson 1981) with the beam and its load turned into a skew plane, and the
// section's weak axis in that plane: the 3D element must reproduce the planar closed form.
TEST(SpatialCorotationalBeam, ElasticaInASkewPlane) {
  const Eigen::Matrix3d T = Exp({0.6, -0.9, 0.4});  // plane's axes: T x, T y (bending), T z
  const int n = 32;
  const double L = 1.0, EI = 10.0;
  SpatialChain c;
  for (int i = 0; i <= n; ++i) {
    NodePose p;
    p.x = T * Eigen::Vector3d(L * i / n, 0, 0);
    p.R = T;  // node frames at rest: the plane's axes
    c.rest.push_back(p);
  }
  for (int k = 0; k < n; ++k) {
    SpatialCorotationalElement e;
    e.node_a = k;
    e.node_b = k + 1;
    e.length_m = L / n;
    e.EA_N = 1e9;
    e.GJ_Nm2 = 5;
    e.EIy_Nm2 = 40;  // the stiff axis out of the plane
    e.EIz_Nm2 = EI;
    c.elements.push_back(e);  // element axes = node axes
  }
  Eigen::VectorXd F = Eigen::VectorXd::Zero(6 * (n + 1));
  F.segment<3>(6 * n) = T * Eigen::Vector3d(0, -2.0 * EI / (L * L), 0);
  const Eigen::Vector3d tip = T.transpose() * c.Solve(F, 8).back().x;
  std::printf("skew elastica: tip deflection %.5f L (0.49346), x %.5f L (0.83936), out of plane %.1e\n", -tip.y(),
              tip.x(), tip.z());
  EXPECT_NEAR(-tip.y(), 0.49346, 5e-4);  // the planar 32-element test's bound
  EXPECT_NEAR(tip.x(), 0.83936, 5e-4);
  EXPECT_NEAR(tip.z(), 0.0, 1e-10);
}

}  // namespace
}  // namespace flexstress::fem
