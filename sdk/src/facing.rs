//! Left and right kept along a track. A network reading a single frame can take a person
//! for their mirror image, left and right labels exchanged (a crouched or turned body
//! gives it little to tell them apart), and it may do so in one frame and not the next.
//! The two readings are far apart (each hand on the other side of the body), so
//! across frames the question is easy: the true pose moves little in 1/30 s, so of a new
//! pose and its side-swapped copy the one nearer the track's recent poses carries the
//! track's labelling. Which labelling is right is then the network's majority over the
//! track: each frame votes for the track's labelling or against it, and a track whose
//! labelling loses the vote is relabelled whole. No allocation: a few sums per frame.
//!
//! What it cannot mend: a network that reads a person the wrong way round for a whole
//! run wins every vote. The round-4 models' swapped frames are that, or poses wrong
//! whichever way they are labelled (on test-hard the better labelling of every frame would
//! gain 5 mm of 186), so on 2000 frames a split keeping the facing changes the error by
//! -0.1 mm (test-seen) to +0.8 mm (test-hard): the fix for those lies in training, and
//! [`crate::EngineOptions::keep_facing`] is off by default. The direction of travel is
//! not used: people walk sideways and backwards, and the data engine's runs walk in place.

use crate::skeleton::{Pose, MIRROR, NUM_JOINTS};

/// A decisive frame: swapping the sides moves the pose at least this much nearer to (or
/// farther from) the track's recent poses, mean over joints, metres. Frames where left
/// and right nearly meet, or where the recent poses are no guide, fall below and do not
/// vote.
pub const DECISIVE_M: f32 = 0.01;

/// `pose` with its left and right labels exchanged (positions unchanged): what the
/// network says when it takes the person for their mirror image.
pub fn swap_sides(pose: &Pose) -> Pose {
    let mut out = *pose;
    for (o, &m) in out.iter_mut().zip(MIRROR.iter()) {
        *o = pose[m];
    }
    out
}

/// Mean joint distance between `a` and `b` with their pelvises put together (the person
/// moves between frames; the labelling is in the shape).
fn shape_distance(a: &Pose, b: &Pose) -> f32 {
    let (pa, pb) = (a[0], b[0]);
    let mut sum = 0.0;
    for (p, q) in a.iter().zip(b.iter()) {
        let d = [
            (p[0] - pa[0]) - (q[0] - pb[0]),
            (p[1] - pa[1]) - (q[1] - pb[1]),
            (p[2] - pa[2]) - (q[2] - pb[2]),
        ];
        sum += (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    }
    sum / NUM_JOINTS as f32
}

/// How much nearer `pose` comes to `recent` (the track's last poses, in its labelling)
/// with its sides swapped: mean over the recent poses of the distance as it is less the
/// distance swapped, metres. Positive: the swapped copy continues the track. Zero
/// without recent poses.
pub fn swap_gain(pose: &Pose, recent: &[Pose]) -> f32 {
    if recent.is_empty() {
        return 0.0;
    }
    let swapped = swap_sides(pose);
    let mut gain = 0.0;
    for r in recent {
        gain += shape_distance(pose, r) - shape_distance(&swapped, r);
    }
    gain / recent.len() as f32
}

/// A track's vote: decisive frames whose network pose had the track's labelling, and
/// those that had the other.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Votes {
    /// Frames the network agreed with the track's labelling.
    pub agree: u32,
    /// Frames it took the other.
    pub disagree: u32,
}

/// What [`keep`] did to the newest pose.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Kept {
    /// The newest pose as returned is the network's with its sides swapped.
    pub swapped: bool,
    /// The whole track was relabelled (its labelling had lost the vote).
    pub relabelled: bool,
}

/// Keep the track's labelling: `history` is the track's poses, oldest first, the newest
/// (last) the network's for this frame and the `recent` before it in the track's
/// labelling. The newest is swapped when that continues the track decisively (by
/// [`DECISIVE_M`]: a pose that is near its own mirror is left as read); a decisive frame
/// votes; when the track's labelling has fewer votes than the other, every pose of the
/// history is swapped and the votes with them. Returns what was done to the newest pose
/// relative to the network's.
pub fn keep(history: &mut [Pose], recent: usize, votes: &mut Votes) -> Kept {
    let n = history.len();
    let recent = recent.min(n.saturating_sub(1));
    if recent == 0 {
        return Kept {
            swapped: false,
            relabelled: false,
        };
    }
    let (past, newest) = history.split_at_mut(n - 1);
    let newest = &mut newest[0];
    let gain = swap_gain(newest, &past[n - 1 - recent..]);
    let mut swapped = gain > DECISIVE_M;
    if swapped {
        *newest = swap_sides(newest);
    }
    if gain > DECISIVE_M {
        votes.disagree += 1;
    } else if gain < -DECISIVE_M {
        votes.agree += 1;
    }
    let relabelled = votes.disagree > votes.agree;
    if relabelled {
        for p in history.iter_mut() {
            *p = swap_sides(p);
        }
        std::mem::swap(&mut votes.agree, &mut votes.disagree);
        swapped = !swapped;
    }
    Kept {
        swapped,
        relabelled,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::skeleton::Joint;

    /// A walking-like pose: the left arm forward and the right back, legs the other way,
    /// facing +x, moving with `t`.
    fn pose(t: f32) -> Pose {
        let mut p = [[0.0f32; 3]; NUM_JOINTS];
        for (j, q) in p.iter_mut().enumerate() {
            let side = match MIRROR[j].cmp(&j) {
                std::cmp::Ordering::Greater => 1.0, // a left joint (its mirror comes later)
                std::cmp::Ordering::Less => -1.0,
                std::cmp::Ordering::Equal => 0.0,
            };
            let swing = if j < 18 { 0.3 } else { -0.3 } * side * (1.0 + 0.1 * t);
            *q = [
                t * 0.04 + swing * (j % 6) as f32 / 5.0,
                0.2 * side,
                1.0 - 0.03 * j as f32,
            ];
        }
        p
    }

    #[test]
    fn swapping_twice_is_the_pose_and_midline_joints_stay() {
        let p = pose(0.0);
        assert_eq!(swap_sides(&swap_sides(&p)), p);
        let s = swap_sides(&p);
        assert_eq!(s[Joint::Pelvis as usize], p[Joint::Pelvis as usize]);
        assert_ne!(s[Joint::LWrist as usize], p[Joint::LWrist as usize]);
        assert_eq!(s[Joint::LWrist as usize], p[Joint::RWrist as usize]);
    }

    #[test]
    fn a_swapped_frame_is_put_back_and_a_wrong_start_loses_the_vote() {
        // Frames 0..10 of the network: frame 4 read swapped.
        let mut history = [pose(0.0); 5];
        let mut votes = Votes::default();
        for t in 1..10usize {
            let raw = pose(t as f32);
            let net = if t == 4 { swap_sides(&raw) } else { raw };
            history.rotate_left(1);
            history[4] = net;
            // Frame t has t frames before it in the track.
            let kept = keep(&mut history, t.min(4), &mut votes);
            assert_eq!(kept.swapped, t == 4, "frame {t}");
            assert!(!kept.relabelled);
            assert_eq!(history[4], raw, "frame {t}: the track's labelling");
        }
        assert_eq!(
            votes,
            Votes {
                agree: 8,
                disagree: 1
            }
        );

        // A track that starts on a swapped frame: the next frames, read right, outvote it
        // at once and the whole window is relabelled.
        let mut history = [swap_sides(&pose(0.0)); 5];
        let mut votes = Votes::default();
        history.rotate_left(1);
        history[4] = pose(1.0);
        let kept = keep(&mut history, 1, &mut votes);
        assert!(kept.relabelled && !kept.swapped, "{kept:?}");
        assert!(history
            .iter()
            .all(|p| p[Joint::LWrist as usize] != swap_sides(p)[Joint::LWrist as usize]));
        assert_eq!(history[0], pose(0.0));
        assert_eq!(history[4], pose(1.0));
        assert_eq!(
            votes,
            Votes {
                agree: 1,
                disagree: 0
            }
        );
    }

    #[test]
    fn a_pose_with_its_sides_together_does_not_vote_and_a_lone_pose_is_left_alone() {
        // Each left joint where its right one is: swapping changes nothing.
        let mut flat = [[0.0f32; 3]; NUM_JOINTS];
        for (j, q) in flat.iter_mut().enumerate() {
            *q = [0.0, 0.0, 1.0 - 0.03 * j.min(MIRROR[j]) as f32];
        }
        let mut history = [flat; 5];
        let mut votes = Votes::default();
        let kept = keep(&mut history, 4, &mut votes);
        assert_eq!(votes, Votes::default(), "the swapped copy is as near");
        assert!(!kept.relabelled && !kept.swapped);
        let mut one = [pose(0.0)];
        assert!(!keep(&mut one, 4, &mut votes).swapped);
        assert_eq!(swap_gain(&pose(0.0), &[]), 0.0);
    }
}
