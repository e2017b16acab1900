//! Bending stiffness of the line bundle without rotational state (MoorDyn's joint form,
//! MODEL.md section 3).

use glam::DVec2;

/// The forces of one bent joint, lb: on the node before it, the joint node and the node
/// after it. `q1`, `q2` are the unit directions of the segments into and out of the joint,
/// `l1`, `l2` their lengths, ft; `ei` the bundle's EI, lb ft^2. The moment EI kappa with
/// kappa = 4/(l1+l2) sqrt((1 - q1.q2)/2) acts as M/l1 on the node before (perpendicular to
/// q1) and M/l2 on the node after (perpendicular to q2), each toward opening the angle, and
/// minus their sum on the joint node: no net force, no net torque. `None` for a straight
/// joint (no moment) or one folded flat (no side to open toward).
#[inline]
pub fn joint_forces(q1: DVec2, l1: f64, q2: DVec2, l2: f64, ei: f64) -> Option<[DVec2; 3]> {
    let cross = q1.perp_dot(q2);
    if cross == 0.0 || l1 <= 0.0 || l2 <= 0.0 {
        return None;
    }
    let kappa = 4.0 / (l1 + l2) * ((1.0 - q1.dot(q2)) / 2.0).max(0.0).sqrt();
    let moment = ei * kappa;
    // Unit normals: q1's toward q2, and q2's toward q1.
    let side = cross.signum();
    let n1 = side * q1.perp();
    let n2 = -side * q2.perp();
    let before = -(moment / l1) * n1;
    let after = (moment / l2) * n2;
    Some([before, -(before + after), after])
}
