//! The forbidden-paths layer among the nodes a picture's summary counts: its turning
//! points (the scene's corners), not the band's extra vertices. A safety band turns each
//! corner into several nodes (its rounded offset); the layer draws one node per corner,
//! the one nearest it, and the start and the goal, so five shapes show the segments
//! between their corners rather than hundreds between the band's vertices.

use super::Teaching;
use crate::geom::{dist, Polygon};
use crate::plan::Plan;

impl Plan {
    /// The start (node 0), the goal (the last node) and, for each corner of `obstacles`'
    /// outer rings (the scene's), the node nearest it, each once, in node order.
    pub fn corner_nodes(&self, obstacles: &[Polygon]) -> Vec<usize> {
        let k = self.nodes.len();
        let mut keep = vec![false; k];
        if k == 0 {
            return Vec::new();
        }
        keep[0] = true;
        keep[k - 1] = true;
        let inner = 1..k.saturating_sub(1);
        for &c in obstacles.iter().flat_map(|o| &o.exterior) {
            let nearest = inner
                .clone()
                .min_by(|&a, &b| dist(self.nodes[a], c).total_cmp(&dist(self.nodes[b], c)));
            if let Some(n) = nearest {
                keep[n] = true;
            }
        }
        (0..k).filter(|&i| keep[i]).collect()
    }

    /// [`Plan::forbidden_pairs`] between [`Plan::corner_nodes`] only; empty above
    /// `max_nodes` nodes (as it is).
    pub fn forbidden_corner_pairs(&self, obstacles: &[Polygon], max_nodes: usize) -> Vec<[u32; 2]> {
        if self.nodes.len() > max_nodes {
            return Vec::new();
        }
        let mut corner = vec![false; self.nodes.len()];
        for i in self.corner_nodes(obstacles) {
            corner[i] = true;
        }
        let mut pairs = self.forbidden_pairs(max_nodes);
        pairs.retain(|&[a, b]| corner[a as usize] && corner[b as usize]);
        pairs
    }
}

#[cfg(test)]
mod tests {
    use crate::scene::Scene;
    use crate::teach::Teaching;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn a_band_draws_forbidden_paths_between_corners_only() {
        // Two squares with a 3-px band: the band rounds each corner into several nodes.
        let s = Scene::from_json(
            r#"{"start":[2,50],"goal":[98,50],"margin":3,"width":100,"height":100,
            "obstacles":[[[20,20],[40,20],[40,40],[20,40]],[[60,60],[80,60],[80,80],[60,80]]]}"#,
        )
        .unwrap();
        let p = crate::plan::plan(&s);
        assert!(p.nodes.len() > 10, "the band adds nodes: {}", p.nodes.len());
        let corners = p.corner_nodes(&s.obstacles);
        assert_eq!(corners.len(), 8 + 2, "{corners:?}");
        // Each corner has its node near (circumscribed corners: a little beyond the band).
        for c in s.obstacles.iter().flat_map(|o| &o.exterior) {
            let near = corners
                .iter()
                .any(|&n| crate::geom::dist(p.nodes[n], *c) <= 2.0 * 3.0);
            assert!(near, "no node within the band of {c:?}");
        }
        let all = p.forbidden_pairs(400);
        let few = p.forbidden_corner_pairs(&s.obstacles, 400);
        assert!(
            !few.is_empty() && few.len() < all.len(),
            "{} of {}",
            few.len(),
            all.len()
        );
        assert!(few.iter().all(|pair| all.contains(pair)));
        for [a, b] in few {
            assert!(corners.contains(&(a as usize)) && corners.contains(&(b as usize)));
        }
        // Above the node cap nothing, as forbidden_pairs.
        assert!(p.forbidden_corner_pairs(&s.obstacles, 5).is_empty());
    }
}
