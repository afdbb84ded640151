//! [`OccupancyMaps`]: the floor plans of one trial's world, rasterised once per resolution for the
//! map-based localisers (`amcl`).

use super::SetupError;
use std::sync::Arc;
use swarmslam_core::OccupancyMap;
use swarmslam_estimators::EstimatorError;
use swarmslam_estimators::localisation::amcl::MAX_MAP_CELLS;
use swarmslam_sim::WorldLayout;

/// The maps built so far in one trial, by resolution (bit pattern), so two `amcl` entries at the
/// same resolution share one.
#[derive(Default)]
pub struct OccupancyMaps {
    built: Vec<(u64, Arc<OccupancyMap>)>,
}

impl OccupancyMaps {
    /// The static geometry of the world `layout` at `resolution` metres per cell.
    ///
    /// # Errors
    /// [`SetupError::Estimator`] for estimator `id` (field `map_resolution`) if the grid would
    /// exceed [`MAX_MAP_CELLS`] cells.
    pub fn get(
        &mut self,
        layout: &WorldLayout,
        resolution: f64,
        id: &str,
    ) -> Result<Arc<OccupancyMap>, SetupError> {
        let key = resolution.to_bits();
        if let Some((_, m)) = self.built.iter().find(|(k, _)| *k == key) {
            return Ok(m.clone());
        }
        let map = layout
            .occupancy_map(resolution, MAX_MAP_CELLS)
            .ok_or_else(|| {
                let (lo, hi) = layout.bounds;
                SetupError::Estimator {
                    id: id.to_owned(),
                    source: EstimatorError::InvalidParameter {
                        field: "map_resolution".into(),
                        message: format!(
                            "{resolution} m over the world's {:.0} m × {:.0} m would exceed \
                             {MAX_MAP_CELLS} cells; use a coarser resolution",
                            hi.x - lo.x,
                            hi.y - lo.y
                        ),
                    },
                }
            })?;
        let map = Arc::new(map);
        self.built.push((key, map.clone()));
        Ok(map)
    }

    /// The map built at `resolution`, if [`Self::get`] built one.
    pub fn built(&self, resolution: f64) -> Option<Arc<OccupancyMap>> {
        let key = resolution.to_bits();
        self.built
            .iter()
            .find(|(k, _)| *k == key)
            .map(|(_, m)| m.clone())
    }
}
