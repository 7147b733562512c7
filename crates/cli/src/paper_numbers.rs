//! The paper's published numbers (KineDiff3D, its Tables 1, 2 and 4), measured on its own data:
//! the bench prints them beside ours as a reference, never as a like-for-like comparison.
//!
//! Its Chamfer numbers are one figure per cell. Its text calls them Chamfer-L1; their scale is
//! that of A-SDF's code (sum of mean squared distances, x1000), our "L2" column.

/// One method's Chamfer numbers for one category: CD-w, CD-s, CD-m (`None`: not reported).
pub struct PaperShape {
    /// Method as the paper names it.
    pub method: &'static str,
    /// Reconstruction CD-w, CD-s, CD-m.
    pub reconstruction: [Option<f32>; 3],
    /// Generation (held-out joint states) CD-w, CD-s, CD-m.
    pub generation: [Option<f32>; 3],
}

/// A joint state error in the joint's own unit.
#[derive(Clone, Copy)]
pub enum JointStateError {
    /// Revolute, degrees.
    Deg(f32),
    /// Prismatic, metres.
    M(f32),
}

/// One method's pose and joint errors for one category (means, as the paper reports them).
pub struct PaperPose {
    /// Method as the paper names it.
    pub method: &'static str,
    /// Rotation error, degrees.
    pub rotation_deg: f32,
    /// Translation error, metres.
    pub translation_m: f32,
    /// Joint state error (`None`: not reported).
    pub joint_state: Option<JointStateError>,
    /// Joint axis angle error, degrees.
    pub axis_deg: Option<f32>,
    /// Joint position error, metres (`None`: not reported, as for prismatic joints).
    pub position_m: Option<f32>,
}

const fn w(rec: f32, gen_: f32) -> ([Option<f32>; 3], [Option<f32>; 3]) {
    ([Some(rec), None, None], [Some(gen_), None, None])
}

const fn wsm(rec: [f32; 3], gen_: [f32; 3]) -> ([Option<f32>; 3], [Option<f32>; 3]) {
    ([Some(rec[0]), Some(rec[1]), Some(rec[2])], [Some(gen_[0]), Some(gen_[1]), Some(gen_[2])])
}

const fn shape(method: &'static str, (reconstruction, generation): ([Option<f32>; 3], [Option<f32>; 3])) -> PaperShape {
    PaperShape { method, reconstruction, generation }
}

const fn pose(method: &'static str, rotation_deg: f32, translation_m: f32, joint_state: Option<JointStateError>, axis_deg: Option<f32>, position_m: Option<f32>) -> PaperPose {
    PaperPose { method, rotation_deg, translation_m, joint_state, axis_deg, position_m }
}

use JointStateError::{Deg, M};

/// The paper's Chamfer rows for `category` on `suite` ("artimage": its Table 1 with A-SDF and
/// CARTO; "reartmix": its Table 4, KineDiff3D only); empty where it reports none.
pub fn shape_rows(suite: &str, category: &str) -> Vec<PaperShape> {
    match (suite, category) {
        ("artimage", "laptop") => vec![shape("A-SDF", w(4.28, 6.17)), shape("CARTO", w(4.11, 5.94)), shape("KineDiff3D", wsm([1.81, 2.21, 1.34], [2.36, 2.13, 2.58]))],
        ("artimage", "eyeglasses") => vec![shape("A-SDF", w(13.17, 16.24)), shape("CARTO", w(11.87, 14.20)), shape("KineDiff3D", wsm([6.90, 7.82, 8.14], [8.71, 8.63, 10.38]))],
        ("artimage", "dishwasher") => vec![shape("A-SDF", w(9.61, 10.31)), shape("CARTO", w(8.52, 10.34)), shape("KineDiff3D", wsm([6.31, 7.41, 5.70], [6.72, 8.24, 7.41]))],
        ("artimage", "scissors") => vec![shape("A-SDF", w(11.71, 18.46)), shape("CARTO", w(12.14, 17.76)), shape("KineDiff3D", wsm([8.68, 10.21, 11.37], [10.61, 12.13, 13.87]))],
        ("artimage", "drawer") => vec![shape("A-SDF", w(16.85, 18.52)), shape("CARTO", w(15.39, 17.10)), shape("KineDiff3D", wsm([5.42, 6.13, 8.04], [6.77, 8.41, 10.35]))],
        ("reartmix", "box") => vec![shape("KineDiff3D", wsm([0.92, 1.31, 1.46], [1.85, 2.02, 2.41]))],
        ("reartmix", "stapler") => vec![shape("KineDiff3D", wsm([2.00, 2.54, 2.31], [2.71, 3.42, 3.67]))],
        ("reartmix", "cutter") => vec![shape("KineDiff3D", wsm([2.65, 2.71, 3.11], [3.45, 3.66, 3.78]))],
        ("reartmix", "scissors") => vec![shape("KineDiff3D", wsm([1.81, 2.53, 2.45], [2.37, 3.01, 2.72]))],
        ("reartmix", "drawer") => vec![shape("KineDiff3D", wsm([1.32, 1.75, 2.04], [1.73, 1.86, 2.94]))],
        _ => Vec::new(),
    }
}

/// The paper's pose rows for `category` on `suite` ("artimage": its Table 2 with GenPose;
/// "reartmix": its Table 4, rotation and translation only); empty where it reports none.
pub fn pose_rows(suite: &str, category: &str) -> Vec<PaperPose> {
    match (suite, category) {
        ("artimage", "laptop") => vec![pose("GenPose", 4.7, 0.064, Some(Deg(3.4)), Some(3.8), Some(0.03)), pose("KineDiff3D", 3.9, 0.042, Some(Deg(3.2)), Some(0.9), Some(0.03))],
        ("artimage", "eyeglasses") => vec![pose("GenPose", 6.7, 0.159, Some(Deg(5.1)), Some(4.2), Some(0.05)), pose("KineDiff3D", 4.6, 0.077, Some(Deg(4.9)), Some(1.8), Some(0.03))],
        ("artimage", "dishwasher") => vec![pose("GenPose", 6.2, 0.140, Some(Deg(3.8)), Some(4.8), Some(0.09)), pose("KineDiff3D", 3.3, 0.052, Some(Deg(2.3)), Some(1.7), Some(0.03))],
        ("artimage", "scissors") => vec![pose("GenPose", 3.8, 0.046, Some(Deg(3.3)), Some(2.8), Some(0.06)), pose("KineDiff3D", 3.8, 0.022, Some(Deg(2.5)), Some(0.5), Some(0.02))],
        ("artimage", "drawer") => vec![pose("GenPose", 4.4, 0.128, Some(M(0.12)), Some(3.3), None), pose("KineDiff3D", 2.8, 0.072, Some(M(0.57)), Some(1.7), None)],
        ("reartmix", "box") => vec![pose("KineDiff3D", 2.9, 0.016, None, None, None)],
        ("reartmix", "stapler") => vec![pose("KineDiff3D", 2.9, 0.029, None, None, None)],
        ("reartmix", "cutter") => vec![pose("KineDiff3D", 2.4, 0.016, None, None, None)],
        ("reartmix", "scissors") => vec![pose("KineDiff3D", 3.9, 0.018, None, None, None)],
        ("reartmix", "drawer") => vec![pose("KineDiff3D", 1.6, 0.017, None, None, None)],
        _ => Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_suite_category_has_the_papers_kinediff3d_rows_and_others_none() {
        for (suite, cats) in [("artimage", ["laptop", "eyeglasses", "dishwasher", "scissors", "drawer"]), ("reartmix", ["box", "stapler", "cutter", "scissors", "drawer"])] {
            for cat in cats {
                assert!(shape_rows(suite, cat).iter().any(|r| r.method == "KineDiff3D" && r.reconstruction[0].is_some()), "{suite} {cat}");
                assert!(pose_rows(suite, cat).iter().any(|r| r.method == "KineDiff3D"), "{suite} {cat}");
            }
        }
        // The suites differ: the scissors' numbers are another dataset's on each.
        assert_ne!(shape_rows("artimage", "scissors")[2].reconstruction[0], shape_rows("reartmix", "scissors")[0].reconstruction[0]);
        assert!(shape_rows("artimage", "box").is_empty() && pose_rows("reartmix", "laptop").is_empty());
    }
}
