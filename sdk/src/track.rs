//! Track identity across frames: each person found in a frame is matched to the nearest
//! live track (box centre within a radius), greedily, largest person first. A track that
//! is not matched in a frame ends, and with it its pose history (the LSTM's window), so a
//! person who leaves and comes back gets a new id and a fresh window.
//!
//! Each track also keeps its left/right labelling ([`crate::facing`]): the engine asks
//! for it with [`Tracker::keep_facing`] after each update.
//!
//! Fixed capacity and no allocation after construction: the engine calls this per frame.

use nalgebra::Point3;

use crate::facing::{self, Kept, Votes};
use crate::skeleton::Pose;

/// Poses a track remembers: the LSTM's look-back.
pub const HISTORY: usize = 5;

/// One live track.
#[derive(Clone, Copy, Debug)]
pub struct Track {
    /// Stable id, unique over the engine's life (never reused).
    pub id: u64,
    /// Box centre of the last frame, world metres.
    pub center: Point3<f64>,
    /// World poses, oldest first, in the track's left/right labelling once
    /// [`Tracker::keep_facing`] has run (else the network's); at a track's start the
    /// first pose fills the window.
    pub history: [Pose; HISTORY],
    /// Frames this track has been seen in.
    pub frames: u64,
    /// The network's vote on the track's labelling so far ([`crate::facing::keep`]).
    pub votes: Votes,
}

impl Track {
    fn new(id: u64, center: Point3<f64>, pose: &Pose) -> Track {
        Track {
            id,
            center,
            history: [*pose; HISTORY],
            frames: 1,
            votes: Votes::default(),
        }
    }

    fn push(&mut self, center: Point3<f64>, pose: &Pose) {
        self.history.rotate_left(1);
        self.history[HISTORY - 1] = *pose;
        self.center = center;
        self.frames += 1;
    }
}

/// The live tracks.
#[derive(Clone, Debug)]
pub struct Tracker {
    tracks: Vec<Track>,
    next: Vec<Track>,
    taken: Vec<bool>,
    radius: f64,
    next_id: u64,
}

impl Tracker {
    /// Room for `capacity` simultaneous tracks; a person is the same track when their box
    /// centre moved less than `radius` metres since the last frame.
    pub fn new(capacity: usize, radius: f64) -> Tracker {
        Tracker {
            tracks: Vec::with_capacity(capacity),
            next: Vec::with_capacity(capacity),
            taken: Vec::with_capacity(capacity),
            radius,
            next_id: 1,
        }
    }

    /// The live tracks (after the last [`Tracker::update`]), in the order of that frame's
    /// people.
    pub fn tracks(&self) -> &[Track] {
        &self.tracks
    }

    /// Which live track the person at `center` continues, if any, given the tracks
    /// already claimed this frame (`taken`, parallel to [`Tracker::tracks`]).
    pub fn match_center(&self, center: &Point3<f64>, taken: &[bool]) -> Option<usize> {
        self.tracks
            .iter()
            .enumerate()
            .filter(|(i, _)| !taken.get(*i).copied().unwrap_or(false))
            .map(|(i, t)| (i, (t.center - center).norm()))
            .filter(|(_, d)| *d < self.radius)
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(i, _)| i)
    }

    /// The tracks of this frame: `people` (box centre, raw world pose) in order, each
    /// continuing its matched track or starting a new one. Unmatched tracks end. At most
    /// the capacity given to [`Tracker::new`] people are kept.
    pub fn update<'a>(&mut self, people: impl Iterator<Item = (Point3<f64>, &'a Pose)>) {
        self.next.clear();
        self.taken.clear();
        self.taken.resize(self.tracks.len(), false);
        let cap = self.tracks.capacity();
        for (center, pose) in people {
            if self.next.len() == cap {
                break;
            }
            let t = match self.match_center(&center, &self.taken) {
                Some(i) => {
                    self.taken[i] = true;
                    let mut t = self.tracks[i];
                    t.push(center, pose);
                    t
                }
                None => {
                    self.next_id += 1;
                    Track::new(self.next_id - 1, center, pose)
                }
            };
            self.next.push(t);
        }
        std::mem::swap(&mut self.tracks, &mut self.next);
    }

    /// Keep live track `i`'s left/right labelling on its newest pose, against up to its
    /// last `HISTORY - 1` poses ([`crate::facing::keep`]); the history is corrected in
    /// place. `None` when there is no track `i`.
    pub fn keep_facing(&mut self, i: usize) -> Option<Kept> {
        let t = self.tracks.get_mut(i)?;
        let recent = (t.frames.saturating_sub(1)).min(HISTORY as u64 - 1) as usize;
        Some(facing::keep(&mut t.history, recent, &mut t.votes))
    }

    /// End every track (the next frame starts afresh).
    pub fn clear(&mut self) {
        self.tracks.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pose(x: f32) -> Pose {
        [[x, 0.0, 1.0]; 26]
    }

    #[test]
    fn ids_follow_people_and_end_with_them() {
        let mut t = Tracker::new(4, 0.5);
        let (a, b) = (Point3::new(0.0, 0.0, 1.0), Point3::new(2.0, 0.0, 1.0));
        t.update([(a, &pose(0.0)), (b, &pose(2.0))].into_iter());
        let ids: Vec<u64> = t.tracks().iter().map(|t| t.id).collect();
        assert_eq!(ids, [1, 2]);
        // They swap order in the detector's list and move a little: ids stay.
        let (a2, b2) = (Point3::new(0.1, 0.0, 1.0), Point3::new(1.9, 0.1, 1.0));
        t.update([(b2, &pose(1.9)), (a2, &pose(0.1))].into_iter());
        let ids: Vec<u64> = t.tracks().iter().map(|t| t.id).collect();
        assert_eq!(ids, [2, 1]);
        let h = &t.tracks()[1].history;
        assert_eq!(h[HISTORY - 1][0][0], 0.1);
        assert_eq!(
            h[HISTORY - 2][0][0],
            0.0,
            "the window is filled by the first pose"
        );
        assert_eq!(h[0][0][0], 0.0);
        assert_eq!(t.tracks()[1].frames, 2);
        // B leaves; A jumps too far: A is a new track, B's is gone.
        t.update([(Point3::new(1.0, 0.0, 1.0), &pose(1.0))].into_iter());
        let ids: Vec<u64> = t.tracks().iter().map(|t| t.id).collect();
        assert_eq!(ids, [3]);
        assert_eq!(t.tracks()[0].frames, 1);
    }

    #[test]
    fn a_track_puts_a_mirror_read_frame_back_and_its_history_with_it() {
        use crate::facing::swap_sides;
        use crate::skeleton::MIRROR;
        // A pose with the left hand forward and the right back, moving along x.
        let walk = |t: f32| -> Pose {
            let mut p = [[0.0f32; 3]; 26];
            for (j, q) in p.iter_mut().enumerate() {
                let side = (MIRROR[j] as f32 - j as f32).signum();
                *q = [
                    t * 0.03 + 0.3 * side * (j % 6) as f32 / 5.0,
                    0.2 * side,
                    1.0,
                ];
            }
            p
        };
        let mut tracker = Tracker::new(2, 0.5);
        for t in 0..8 {
            let truth = walk(t as f32);
            let net = if t == 3 || t == 6 {
                swap_sides(&truth)
            } else {
                truth
            };
            let c = Point3::new(t as f64 * 0.03, 0.0, 1.0);
            tracker.update([(c, &net)].into_iter());
            let kept = tracker.keep_facing(0).expect("one track");
            assert_eq!(kept.swapped, t == 3 || t == 6, "frame {t}");
            let track = &tracker.tracks()[0];
            assert_eq!(track.history[HISTORY - 1], truth, "frame {t}");
            assert!(
                track.history.iter().all(|p| p[6][1] > 0.0),
                "frame {t}: left on the left"
            );
        }
        assert_eq!(tracker.tracks()[0].votes.disagree, 2);
        assert!(tracker.keep_facing(1).is_none());
    }

    #[test]
    fn two_people_cannot_claim_one_track_and_capacity_holds() {
        let mut t = Tracker::new(2, 0.5);
        t.update([(Point3::origin(), &pose(0.0))].into_iter());
        let near = Point3::new(0.05, 0.0, 0.0);
        t.update(
            [
                (Point3::origin(), &pose(0.0)),
                (near, &pose(0.0)),
                (Point3::new(5.0, 0.0, 0.0), &pose(5.0)),
            ]
            .into_iter(),
        );
        let ids: Vec<u64> = t.tracks().iter().map(|t| t.id).collect();
        assert_eq!(
            ids,
            [1, 2],
            "the second claimant starts a new track; the third does not fit"
        );
    }
}
