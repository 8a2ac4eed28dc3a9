#include "dynamics/composite_rigid_body.hpp"

#include "dynamics/equations.hpp"
#include "model/geometry.hpp"
#include "simplification/program_builder.hpp"
#include "simplification/expansion_budget.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

// A rigid body's inertia about a frame's origin, in that frame's axes.
struct BodyInertia {
    ex m = 0;
    Vec3 h{0, 0, 0};  // first moment m c
    Mat3 I;           // about the origin (symmetric)
    BodyInertia() : I(mat3_zero()) {}
};

// A spatial force: moment n about the origin, force f.
struct SpatialForce {
    Vec3 n{0, 0, 0};
    Vec3 f{0, 0, 0};
};

class CompositeRigidBody {
public:
    explicit CompositeRigidBody(const Model& model) : model_(model), b_("_m") {}

    Program run() {
        const int n = model_.dof();
        const size_t L = model_.links.size();
        std::vector<BodyInertia> composite(L);
        // The generated code shows the recursion link by link: h, I the first moment
        // and the inertia about the link frame's origin of the link (h2_x, I2_xy) and
        // of the composite body from it outwards (hc2_x, Ic2_xy, mc2); 1-based link
        // numbers in model order.
        for (size_t l = 0; l < L; ++l) {
            b_.set_section("link '" + model_.links[l].name + "': inertia about its frame");
            composite[l] = own_inertia(model_.links[l]);
            name(composite[l], "", l);
        }
        std::vector<std::vector<ex>> M(n, std::vector<ex>(n, 0));
        // The entry of the joints of links a and b. With coupled joints the recursion
        // gives M of every moving joint, and the reduced M_r = Sᵀ M S sums each one
        // into its coordinates' entry, times the multipliers (defined at the end).
        const bool coupled = model_.has_couplings();
        auto put = [&](int a, int b, const ex& v) {
            const JointDrive da = model_.drive(a), db = model_.drive(b);
            if (!coupled) {
                M[da.index][db.index] = M[db.index][da.index] = v;
                return;
            }
            M[da.index][db.index] += da.scale * db.scale * v;
            if (a != b) M[db.index][da.index] += da.scale * db.scale * v;
        };
        for (size_t l = L; l-- > 0;) {
            const Link& link = model_.links[l];
            b_.set_section("link '" + link.name + "': composite body");
            name(composite[l], "c", l);
            // The composite body in the moved joint frame.
            const BodyInertia in_joint = move(composite[l], link.post);
            if (model_.drive(static_cast<int>(l)).index >= 0) {
                SpatialForce f = unit_acceleration_force(in_joint, link.joint);
                // The diagonal also holds the reflected rotor inertia (equations.hpp).
                put(static_cast<int>(l), static_cast<int>(l), b_.define(project(f, link.joint) + reflected_inertia(link.joint)));
                // Towards the base, through every ancestor joint.
                int child = static_cast<int>(l);
                for (;;) {
                    const Link& c = model_.links[child];
                    f = move(move_joint_force(f, c.joint), c.pre);
                    const int parent = c.parent;
                    if (parent < 0) break;
                    const Link& pl = model_.links[parent];
                    f = move(f, pl.post);
                    if (model_.drive(parent).index >= 0) put(static_cast<int>(l), parent, b_.define(project(f, pl.joint)));
                    child = parent;
                }
            }
            if (link.parent >= 0) {
                const BodyInertia in_parent = move(move_joint(in_joint, link.joint), link.pre);
                composite[link.parent] = sum(composite[link.parent], in_parent);
            }
        }
        b_.set_section("");
        if (coupled)
            for (int i = 0; i < n; ++i)
                for (int j = 0; j <= i; ++j) M[i][j] = M[j][i] = b_.define(M[i][j]);
        Program p = std::move(b_.program());
        for (int i = 0; i < n; ++i)
            for (int j = 0; j <= i; ++j) p.outputs.push_back(M[i][j]);
        return p;
    }

private:
    // m, h and I of a body as mKIND3, hKIND3_x, IKIND3_xy for link index l = 2.
    void name(const BodyInertia& b, const std::string& kind, size_t l) {
        static const char* const axis[] = {"x", "y", "z"};
        const std::string link = std::to_string(l + 1);
        b_.name(b.m, "m" + kind + link);
        for (int r = 0; r < 3; ++r) {
            b_.name(b.h[r], "h" + kind + link + "_" + axis[r]);
            for (int c = r; c < 3; ++c) b_.name(b.I[r][c], "I" + kind + link + "_" + axis[r] + axis[c]);
        }
    }

    ex def(const ex& e) { return b_.define(e); }
    Vec3 def(const Vec3& v) { return {def(v[0]), def(v[1]), def(v[2])}; }

    BodyInertia own_inertia(const Link& link) {
        BodyInertia b;
        if (link.mass.is_zero() && !link.has_inertia) return b;
        b.m = def(link.mass);
        b.h = def(scale(b.m, link.com));
        // Parallel axes: I_O = I_c + m (|c|² 1 − c cᵀ) = I_c + (h·c) 1 − h cᵀ.
        const ex hc = def(dot(b.h, link.com));
        for (int r = 0; r < 3; ++r)
            for (int c = r; c < 3; ++c) {
                ex e = (link.has_inertia ? link.inertia[r][c] : ex(0)) - b.h[r] * link.com[c];
                if (r == c) e += hc;
                b.I[r][c] = b.I[c][r] = def(e);
            }
        return b;
    }

    BodyInertia sum(const BodyInertia& a, const BodyInertia& c) {
        BodyInertia s;
        s.m = def(a.m + c.m);
        s.h = def(add(a.h, c.h));
        for (int r = 0; r < 3; ++r)
            for (int k = r; k < 3; ++k) s.I[r][k] = s.I[k][r] = def(a.I[r][k] + c.I[r][k]);
        return s;
    }

    // The body seen from a frame in which the current frame is placed by t
    // (x_new = R x + p):
    //   h' = R h + m p,  I' = R I Rᵀ + 2 (p·g) 1 − (g pᵀ + p gᵀ) + m (|p|² 1 − p pᵀ),  g = R h.
    // The translation terms are formed inline, so that GiNaC cancels what cancels
    // (for p along one axis, I'_xx = I_xx exactly).
    BodyInertia move(const BodyInertia& b, const Transform& t) {
        BodyInertia out;
        out.m = b.m;
        const Vec3 g = def(mul(t.R, b.h));
        out.h = def(add(g, scale(b.m, t.p)));
        const Mat3 RIRt = rotate(b.I, t.R);
        const ex pg = dot(t.p, g), pp = dot(t.p, t.p);
        for (int r = 0; r < 3; ++r)
            for (int c = r; c < 3; ++c) {
                ex e = RIRt[r][c] - g[r] * t.p[c] - t.p[r] * g[c] - b.m * t.p[r] * t.p[c];
                if (r == c) e += 2 * pg + b.m * pp;
                out.I[r][c] = out.I[c][r] = def(bounded_expand(e, "the mass matrix (composite-rigid-body recursion)"));
            }
        return out;
    }

    // R I Rᵀ. A rotation about z (c = cos, s = sin) in 10 multiplications:
    //   d = I_xx − I_yy,  w = cs I_xy,
    //   I'_xx = I_yy + c² d − 2w,  I'_yy = I_xx + I_yy − I'_xx,
    //   I'_xy = cs d + (2c² − 1) I_xy,  I'_xz = c I_xz − s I_yz,  I'_yz = s I_xz + c I_yz.
    Mat3 rotate(const Mat3& I, const Mat3& R) {
        Mat3 out;
        if (is_identity(R)) return I;
        const bool about_z = R[2][2].is_equal(1) && R[0][2].is_zero() && R[1][2].is_zero() && R[2][0].is_zero() &&
                             R[2][1].is_zero() && R[0][0].is_equal(R[1][1]) && R[0][1].is_equal(-R[1][0]);
        if (about_z && !GiNaC::is_a<GiNaC::numeric>(R[0][0])) {
            const ex c = R[0][0], s = R[1][0];
            const ex cc = def(c * c), cs = def(c * s);
            const ex d = def(I[0][0] - I[1][1]);
            const ex w = def(cs * I[0][1]);
            out[0][0] = def(I[1][1] + cc * d - 2 * w);
            out[1][1] = def(I[0][0] + I[1][1] - out[0][0]);
            out[0][1] = out[1][0] = def(cs * d + (2 * cc - 1) * I[0][1]);
            out[0][2] = out[2][0] = def(c * I[0][2] - s * I[1][2]);
            out[1][2] = out[2][1] = def(s * I[0][2] + c * I[1][2]);
            out[2][2] = I[2][2];
            return out;
        }
        Mat3 RI;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) RI[r][c] = def(R[r][0] * I[0][c] + R[r][1] * I[1][c] + R[r][2] * I[2][c]);
        for (int r = 0; r < 3; ++r)
            for (int c = r; c < 3; ++c) out[r][c] = out[c][r] = def(RI[r][0] * R[c][0] + RI[r][1] * R[c][1] + RI[r][2] * R[c][2]);
        return out;
    }

    // The joint's motion as a transform, with sin and cos of q as temporaries.
    Transform joint_transform(const Joint& j) {
        if (j.type == JointType::Fixed) return Transform::identity();
        const ex q = j.position();
        if (j.type == JointType::Prismatic) return translation(scale(q, j.axis));
        Mat3 R = rot_axis(j.axis, q);
        GiNaC::exmap trig;
        const ex a = trig_angle(q);
        trig[GiNaC::sin(a)] = b_.define_atom(GiNaC::sin(a));
        trig[GiNaC::cos(a)] = b_.define_atom(GiNaC::cos(a));
        for (auto& row : R)
            for (auto& e : row) e = e.subs(trig);
        return rotation(R);
    }

    BodyInertia move_joint(const BodyInertia& b, const Joint& j) { return move(b, joint_transform(j)); }

    // f' = R f, n' = R n + p × f'.
    SpatialForce move(const SpatialForce& s, const Transform& t) {
        SpatialForce out;
        out.f = def(mul(t.R, s.f));
        out.n = def(add(mul(t.R, s.n), cross(t.p, out.f)));
        return out;
    }

    SpatialForce move_joint_force(const SpatialForce& s, const Joint& j) { return move(s, joint_transform(j)); }

    // The force that gives the body a unit acceleration of the joint (momentum of
    // the unit joint velocity): revolute ω = a: f = a × h, n = I a;
    // prismatic v = a: f = m a, n = h × a.
    SpatialForce unit_acceleration_force(const BodyInertia& b, const Joint& j) {
        SpatialForce s;
        if (j.type == JointType::Revolute) {
            s.f = def(cross(j.axis, b.h));
            s.n = def(mul(b.I, j.axis));
        } else if (j.type == JointType::Prismatic) {
            s.f = def(scale(b.m, j.axis));
            s.n = def(cross(b.h, j.axis));
        }
        return s;
    }

    // S_jᵀ f.
    static ex project(const SpatialForce& s, const Joint& j) {
        return j.type == JointType::Revolute ? dot(j.axis, s.n) : dot(j.axis, s.f);
    }

    const Model& model_;
    ProgramBuilder b_;
};

}  // namespace

Program composite_rigid_body_mass_matrix(const Model& model) { return CompositeRigidBody(model).run(); }

}  // namespace eomgen
