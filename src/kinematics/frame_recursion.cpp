#include "kinematics/frame_recursion.hpp"

#include "kinematics/joint_frames.hpp"
#include "model/geometry.hpp"
#include "simplification/program_builder.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

Mat3 times(const Mat3& A, const Mat3& B, const Keep& keep) {
    if (is_identity(B)) return A;
    if (is_identity(A)) return B;
    return keep(mul(A, B));
}

Vec3 times(const Mat3& A, const Vec3& v, const Keep& keep) { return is_zero(v) ? v : keep(mul(A, v)); }

Vec3 plus(const Vec3& a, const Vec3& b, const Keep& keep) {
    if (is_zero(b)) return a;
    if (is_zero(a)) return b;
    return keep(add(a, b));
}

void append(std::vector<ex>& out, const Vec3& v) { out.insert(out.end(), v.begin(), v.end()); }

}  // namespace

FrameRecursionPrograms frame_recursion_programs(const Model& model, const std::string& prefix) {
    ProgramBuilder builder(prefix);
    const Keep keep(&builder);
    const size_t links = model.links.size();
    // Per link, base axes: orientation, origin, joint axis, and the offsets
    // o_i − p_parent (to_joint) and p_i − o_i (from_joint).
    std::vector<Mat3> R(links);
    std::vector<Vec3> p(links), z(links), to_joint(links), from_joint(links);
    for (size_t i = 0; i < links; ++i) {
        const Link& link = model.links[i];
        keep.section("link '" + link.name + "': pose");
        const JointFrames jf(link, keep);
        const Mat3 R_parent = link.parent >= 0 ? R[link.parent] : mat3_identity();
        const Vec3 p_parent = link.parent >= 0 ? p[link.parent] : Vec3{0, 0, 0};
        const Mat3 R_joint = times(R_parent, jf.pre_R, keep);
        to_joint[i] = times(R_parent, link.pre.p, keep);
        const Vec3 joint_point = plus(p_parent, to_joint[i], keep);
        z[i] = times(R_joint, link.joint.axis, keep);
        const Mat3 R_moved = times(R_joint, jf.joint_R, keep);
        Vec3 slide{0, 0, 0};
        if (link.joint.type == JointType::Prismatic) slide = keep(scale(link.joint.position(), z[i]));
        from_joint[i] = plus(slide, times(R_moved, link.post.p, keep), keep);
        p[i] = plus(joint_point, from_joint[i], keep);
        R[i] = times(R_moved, jf.post_R, keep);
    }
    // The frames: the links', then the extra ones (their link, their offset from its
    // origin in base axes, their orientation).
    struct Placed {
        std::string name;
        int link;
        Vec3 offset;
        Mat3 R;
        Vec3 p;
    };
    std::vector<Placed> frames;
    for (size_t i = 0; i < links; ++i) frames.push_back({model.links[i].name, static_cast<int>(i), {0, 0, 0}, R[i], p[i]});
    for (const Frame& extra : model.frames) {
        keep.section("frame '" + extra.name + "': pose");
        const Vec3 offset = times(R[extra.parent], extra.origin.p, keep);
        frames.push_back({extra.name, extra.parent, offset, times(R[extra.parent], keep(extra.origin.R), keep),
                          plus(p[extra.parent], offset, keep)});
    }
    FrameRecursionPrograms out;
    std::vector<ex> poses, jacobians;
    const int n = model.dof();
    for (const Placed& f : frames) {
        for (const auto& row : f.R) poses.insert(poses.end(), row.begin(), row.end());
        append(poses, f.p);
        keep.section("frame '" + f.name + "': Jacobian");
        std::vector<Vec3> v(n, Vec3{0, 0, 0}), w(n, Vec3{0, 0, 0});
        Vec3 d = f.offset;  // p_f − p_i for the link i reached
        for (int i = f.link; i >= 0; i = model.links[i].parent) {
            d = plus(d, from_joint[i], keep);  // p_f − o_i
            // (a coupled joint adds its multiplier times its column to its leader's)
            const JointDrive drive = model.drive(i);
            const int j = drive.index;
            auto column = [&](const Vec3& c) { return drive.scale.is_equal(1) ? c : keep(scale(drive.scale, c)); };
            auto into = [&](Vec3& sum, const Vec3& c) { sum = is_zero(sum) ? column(c) : keep(add(sum, column(c))); };
            if (j >= 0 && model.links[i].joint.type == JointType::Revolute) {
                into(v[j], keep(cross(z[i], d)));
                into(w[j], z[i]);
            } else if (j >= 0) {
                into(v[j], z[i]);
            }
            d = plus(d, to_joint[i], keep);  // p_f − p_parent
        }
        for (int j = 0; j < n; ++j) {
            append(jacobians, v[j]);
            append(jacobians, w[j]);
        }
    }
    keep.section("");
    out.poses = builder.program();
    out.poses.outputs = poses;
    out.jacobians = builder.program();
    out.jacobians.outputs = jacobians;
    return out;
}

}  // namespace eomgen
