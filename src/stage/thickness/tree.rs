//! The faces placed from the centre: a breadth-first tree over the faces (each reached by the
//! fewest hinges), and each face's motion in the centre face's frame with its derivative with
//! respect to every hinge line crossed on the way.

use super::closure::{CreaseHinges, Motion, fold_across};
use super::sheet::Sheet;
use glam::{DVec2, DVec3};
use std::collections::VecDeque;

/// A face's motion, and `d position / d offset` of each hinge line crossed to reach it as
/// (segment, line, vector).
pub type Placed = (Motion, Vec<(usize, usize, DVec3)>);

/// How each face is reached from the centre face.
#[derive(Debug, Clone, PartialEq)]
pub struct Tree {
    /// The centre face (the one whose centroid is nearest the middle of the pattern).
    pub root: usize,
    /// Faces in the order they are reached (the root first).
    pub order: Vec<usize>,
    /// Each face's parent and the crossing to it: (parent face, segment, the segment's end seen
    /// from which the face is on the left); `None` for the root and faces never reached.
    pub parent: Vec<Option<(usize, usize, usize)>>,
}

impl Tree {
    /// The tree of `sheet`'s faces, across every edge two faces share; `None` without faces.
    pub fn new(sheet: &Sheet) -> Option<Tree> {
        let faces = &sheet.faces;
        let (lo, hi) = sheet
            .points
            .iter()
            .fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(*p), hi.max(*p))
            });
        let middle = 0.5 * (lo + hi);
        let centroid = |f: usize| faces[f].v.iter().map(|&v| sheet.points[v]).sum::<DVec2>() / 3.0;
        let root = (0..faces.len()).min_by(|&a, &b| {
            (centroid(a) - middle)
                .length()
                .total_cmp(&(centroid(b) - middle).length())
        })?;
        let mut on_edge: Vec<Vec<usize>> = vec![Vec::new(); sheet.ends.len()];
        for (f, face) in faces.iter().enumerate() {
            for &e in &face.edges {
                on_edge[e].push(f);
            }
        }
        let mut parent = vec![None; faces.len()];
        let mut reached = vec![false; faces.len()];
        reached[root] = true;
        let mut order = vec![root];
        let mut queue = VecDeque::from([root]);
        while let Some(f) = queue.pop_front() {
            for k in 0..3 {
                let e = faces[f].edges[k];
                // The side runs v[k] -> v[k+1] with `f` on its left: seen from v[k+1], the face
                // across is on the left.
                let from = faces[f].v[(k + 1) % 3];
                for &g in &on_edge[e] {
                    if !reached[g] {
                        reached[g] = true;
                        parent[g] = Some((f, e, from));
                        order.push(g);
                        queue.push_back(g);
                    }
                }
            }
        }
        Some(Tree {
            root,
            order,
            parent,
        })
    }

    /// Each reached face's motion from the flat sheet to its place (the root's is the
    /// identity), with `d position / d offset` of every hinge line crossed on the way as
    /// (segment, line, vector): the same for every point of the face.
    pub fn place(&self, sheet: &Sheet, hinges: &[CreaseHinges]) -> Vec<Option<Placed>> {
        let mut placed: Vec<Option<Placed>> = vec![None; sheet.faces.len()];
        placed[self.root] = Some((Motion::IDENTITY, Vec::new()));
        for &f in &self.order[1..] {
            let (p, e, from) = self.parent[f].expect("every face but the root has a parent");
            let (mut motion, mut gradient) = placed[p].clone().expect("parents come first");
            fold_across(sheet, e, from, &hinges[e], &mut motion, |j, g| {
                gradient.push((e, j, g))
            });
            placed[f] = Some((motion, gradient));
        }
        placed
    }
}
