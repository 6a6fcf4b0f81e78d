//! Test oracle (independent of the engine): poses of the bodies of an
//! imported [`OsimModel`] at q, composed directly from the importer's IR as
//! OpenSim does (quaternions, no joint unrolling): X_G_child = X_G_parent · X_PF · X_joint(q) · X_CF⁻¹,
//! X_joint = (R₁R₂R₃ body-fixed about the rotation axes, Σ fᵢ·axisᵢ along the
//! translation axes in the parent joint frame).
#![allow(dead_code)]
use armstiff::geometry::V3;
use armstiff::osim::frame::{frame_pose, Pose};
use armstiff::osim::ir::{AxisKind, BodyRef, FixedFrame, OsimModel};
use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion};

/// Ground poses of all bodies at q (rad / m, model coordinate order);
/// `poses` is resized once to the number of bodies.
pub fn body_poses(model: &OsimModel, q: &[f64], poses: &mut Vec<Pose>) {
    poses.resize(model.bodies.len(), Pose::identity());
    for j in &model.joints {
        let parent = match j.parent.body {
            BodyRef::Ground => Pose::identity(),
            BodyRef::Body(b) => poses[b],
        };
        let x_pf = frame_pose(j.parent.translation_m, j.parent.rotation_xyz_rad);
        let x_cf = frame_pose(j.child.translation_m, j.child.rotation_xyz_rad);
        let mut rot = UnitQuaternion::identity();
        let mut trans = V3::zeros();
        for ax in &j.axes {
            let x = ax.coordinate.map_or(0.0, |c| q[c]);
            let v = ax.function.value(x);
            let a = V3::from(ax.axis);
            match ax.kind {
                AxisKind::Rotation => rot *= UnitQuaternion::from_axis_angle(&Unit::new_normalize(a), v),
                AxisKind::Translation => trans += v * a,
            }
        }
        let x_joint = Isometry3::from_parts(Translation3::from(trans), rot);
        poses[j.child_body] = parent * x_pf * x_joint * x_cf.inverse();
    }
}

/// Ground pose of a fixed frame given the body poses.
pub fn fixed_frame_pose(frame: &FixedFrame, poses: &[Pose]) -> Pose {
    let base = match frame.body {
        BodyRef::Ground => Pose::identity(),
        BodyRef::Body(b) => poses[b],
    };
    base * frame_pose(frame.translation_m, frame.rotation_xyz_rad)
}

/// Ground position of a point `p` (m) given in `frame`.
pub fn point_in_ground(frame: &FixedFrame, p: [f64; 3], poses: &[Pose]) -> V3 {
    (fixed_frame_pose(frame, poses) * nalgebra::Point3::from(V3::from(p))).coords
}
