// The integrator's reduced mass matrix M_red = P^T M_ext P (sim_multibody.hpp), built by the
// composite-rigid-body algorithm on Simbody's composite body inertias.
//
// Conventions (Simbody's): spatial vectors are [angular; linear], in Ground. For a mobility a
// (one generalized speed) on body B_a, S_a is the spatial velocity of B_a's origin per unit
// u_a; R_B (SimbodyMatterSubsystem::calcCompositeBodyInertias) is the spatial inertia of B and
// everything outboard of it, welded in the current configuration, about B's origin. Then
//   F_a = R_{B_a} S_a                        (a spatial force at B_a's origin)
//   M_ext(a, c) = S_c . shift(F_a, o_{B_a} -> o_{B_c})
// for every mobility c on B_a or on one of its ancestors, where shifting a force [n; f] from
// point p to point o gives [n + (p - o) x f; f]; every other entry is zero (bodies on separate
// branches do not couple through M). This is Featherstone's composite-rigid-body algorithm
// (Rigid Body Dynamics Algorithms, 2008, Section 6.2) with Simbody's composite inertias;
// about 30 six-vector dot products per mobility instead of one O(n) product M v per column.
//
// A pin's S from its mobilizer frame M: unit angular velocity along M's z through M's origin,
//   S = [z_G; z_G x (o_B - o_M)].
// The free trunk's six u are w_FM and v_FM in F (Simbody's Free mobilizer); with F = Ground
// and M = B (identity frames, how Multibody builds it) S is the identity. The route applies
// when every mobilizer is a pin, a weld or such a free base; other trees take calcM.
//
// Reduction: robot column k is e_k + N_k e_{r_k} (rotor r_k of joint k, gear ratio N_k), so
//   M_red(k, l) = M_ext(k, l) + N_k M_ext(r_k, l) + N_l M_ext(k, r_l) + N_k N_l M_ext(r_k, r_l).

#include <stdexcept>

#include "sim_multibody.hpp"

namespace footfall::model {
namespace {
bool is_identity(const SimTK::Transform& X) {
  for (int r = 0; r < 3; ++r) {
    if (X.p()[r] != 0.0) return false;
    for (int c = 0; c < 3; ++c)
      if (X.R()[r][c] != (r == c ? 1.0 : 0.0)) return false;
  }
  return true;
}
}  // namespace

void Multibody::setup_composite_mass_matrix() {
  crba_bodies_.clear();
  crba_ok_ = true;
  const SimTK::State& s = default_state_;
  for (SimTK::MobilizedBodyIndex i(1); i < matter_->getNumBodies(); ++i) {
    const SimTK::MobilizedBody& mb = matter_->getMobilizedBody(i);
    CrbaBody b;
    b.parent = static_cast<int>(mb.getParentMobilizedBody().getMobilizedBodyIndex());
    if (b.parent >= static_cast<int>(i)) crba_ok_ = false;  // not in topological order
    b.u0 = mb.getFirstUIndex(s);
    b.nu = mb.getNumU(s);
    const SimTK::Transform X_BM = mb.getDefaultOutboardFrame();
    b.z_B = SimTK::Vec3(X_BM.R().z());
    b.p_BM = X_BM.p();
    if (SimTK::MobilizedBody::Pin::isInstanceOf(mb)) {
      b.kind = CrbaBody::kPin;
    } else if (SimTK::MobilizedBody::Weld::isInstanceOf(mb)) {
      b.kind = CrbaBody::kWeld;
    } else if (SimTK::MobilizedBody::Free::isInstanceOf(mb) && b.parent == 0 &&
               is_identity(mb.getDefaultInboardFrame()) && is_identity(X_BM)) {
      b.kind = CrbaBody::kFreeBase;
    } else {
      crba_ok_ = false;
    }
    crba_bodies_.push_back(b);
  }
}

// M_ext over every mobility (rotors included) into w.Mx (nu_ext x nu_ext). Position stage.
void Multibody::composite_mass_matrix_ext(const SimTK::State& s, ReducedScratch& w) const {
  const int nu_ext = s.getNU();
  if (w.Mx.rows() != nu_ext) w.Mx.resize(nu_ext, nu_ext);
  w.Mx.setZero();
  matter_->calcCompositeBodyInertias(s, w.R);
  const auto nb = static_cast<int>(crba_bodies_.size());
  w.S.resize(static_cast<size_t>(nu_ext));
  w.o.resize(static_cast<size_t>(nb) + 1);
  w.o[0] = SimTK::Vec3(0);
  for (int i = 0; i < nb; ++i) {
    const CrbaBody& b = crba_bodies_[static_cast<size_t>(i)];
    const SimTK::Transform& X_GB =
        matter_->getMobilizedBody(SimTK::MobilizedBodyIndex(i + 1)).getBodyTransform(s);
    w.o[static_cast<size_t>(i) + 1] = X_GB.p();
    if (b.kind == CrbaBody::kPin) {
      const SimTK::Vec3 z_G = X_GB.R() * b.z_B;
      const SimTK::Vec3 r_MB = -(X_GB.R() * b.p_BM);  // o_B - o_M
      w.S[static_cast<size_t>(b.u0)] = SimTK::SpatialVec(z_G, SimTK::cross(z_G, r_MB));
    } else if (b.kind == CrbaBody::kFreeBase) {
      for (int k = 0; k < 6; ++k) {
        SimTK::SpatialVec e(SimTK::Vec3(0), SimTK::Vec3(0));
        e[k / 3][k % 3] = 1.0;
        w.S[static_cast<size_t>(b.u0) + static_cast<size_t>(k)] = e;
      }
    }
  }
  for (int i = 0; i < nb; ++i) {
    const CrbaBody& b = crba_bodies_[static_cast<size_t>(i)];
    const SimTK::SpatialInertia& R = w.R[SimTK::MobilizedBodyIndex(i + 1)];
    const SimTK::Vec3& o_a = w.o[static_cast<size_t>(i) + 1];
    for (int a = b.u0; a < b.u0 + b.nu; ++a) {
      const SimTK::SpatialVec F = R * w.S[static_cast<size_t>(a)];
      // The same body (c <= a), then each ancestor up to Ground.
      for (int c = b.u0; c <= a; ++c) {
        const double m = ~w.S[static_cast<size_t>(c)] * F;
        w.Mx(a, c) = m;
        w.Mx(c, a) = m;
      }
      for (int j = b.parent; j > 0; j = crba_bodies_[static_cast<size_t>(j) - 1].parent) {
        const CrbaBody& anc = crba_bodies_[static_cast<size_t>(j) - 1];
        const SimTK::Vec3 n = F[0] + SimTK::cross(o_a - w.o[static_cast<size_t>(j)], F[1]);
        const SimTK::SpatialVec F_j(n, F[1]);
        for (int c = anc.u0; c < anc.u0 + anc.nu; ++c) {
          const double m = ~w.S[static_cast<size_t>(c)] * F_j;
          w.Mx(a, c) = m;
          w.Mx(c, a) = m;
        }
      }
    }
  }
}

void Multibody::reduce_by_rotors(ReducedScratch& w) const {
  w.M = w.Mx.topLeftCorner(nu_, nu_);
  for (const Rotor& a : rotors_) {
    const int j = joint_u_[a.joint];
    for (int k = 0; k < nu_; ++k) {
      w.M(j, k) += a.ratio * w.Mx(a.u, k);
      w.M(k, j) += a.ratio * w.Mx(k, a.u);
    }
    for (const Rotor& b : rotors_)
      w.M(j, joint_u_[b.joint]) += a.ratio * b.ratio * w.Mx(a.u, b.u);
  }
}

void Multibody::composite_mass_matrix(const SimTK::State& s, ReducedScratch& w) const {
  composite_mass_matrix_ext(s, w);
  reduce_by_rotors(w);
}

}  // namespace footfall::model
