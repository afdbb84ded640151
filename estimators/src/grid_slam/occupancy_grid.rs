//! A dense binary occupancy grid `MAP(c) ∈ {0, 1}` (docs/estimators.md#grid_scanmatch_slam).

/// Binary grid over `[x_min, x_max) × [y_min, y_max)` with square cells, stored as one byte per
/// cell. Cell `(i, j)` covers `[x_min + i c_s, x_min + (i+1) c_s) × …`; docs/estimators.md#grid_scanmatch_slam indexes cells with
/// `floor(x / c_s)`, which is this with the origin at `(x_min, y_min)`.
#[derive(Clone, Debug, PartialEq)]
pub struct OccupancyGrid {
    origin: [f64; 2],
    inv_cell: f64,
    cell: f64,
    nx: usize,
    ny: usize,
    cells: Vec<u8>,
}

impl OccupancyGrid {
    /// An empty grid; `nx = ceil((x_max − x_min) / cell)`, likewise `ny`.
    pub fn new(x_min: f64, y_min: f64, x_max: f64, y_max: f64, cell: f64) -> Self {
        let nx = ((x_max - x_min) / cell).ceil().max(1.0) as usize;
        let ny = ((y_max - y_min) / cell).ceil().max(1.0) as usize;
        Self {
            origin: [x_min, y_min],
            inv_cell: 1.0 / cell,
            cell,
            nx,
            ny,
            cells: vec![0; nx * ny],
        }
    }

    /// Cell size, metres.
    pub fn cell_size(&self) -> f64 {
        self.cell
    }

    /// `(nx, ny)`.
    pub fn dims(&self) -> (usize, usize) {
        (self.nx, self.ny)
    }

    /// World position of the grid's lower-left corner `(x_min, y_min)`, metres.
    pub fn origin(&self) -> [f64; 2] {
        self.origin
    }

    /// The cells, row by row from `y_min` (cell `(i, j)` at `j · nx + i`), 1 if occupied.
    pub fn cells(&self) -> &[u8] {
        &self.cells
    }

    /// The cell holding `(x, y)`, if inside the grid. For a non-negative offset, truncation is
    /// `floor` (and avoids a libm call on baseline x86-64); negative offsets are outside.
    #[inline]
    fn index(&self, x: f64, y: f64) -> Option<(usize, usize)> {
        let u = (x - self.origin[0]) * self.inv_cell;
        let v = (y - self.origin[1]) * self.inv_cell;
        if u >= 0.0 && v >= 0.0 {
            let (i, j) = (u as usize, v as usize);
            if i < self.nx && j < self.ny {
                return Some((i, j));
            }
        }
        None
    }

    /// `MAP` at the cell holding `(x, y)`; cells outside the grid are 0.
    #[inline]
    pub fn occupied(&self, x: f64, y: f64) -> bool {
        self.index(x, y)
            .is_some_and(|(i, j)| self.cells[j * self.nx + i] != 0)
    }

    /// Marks the cell holding `(x, y)` and its `(2k+1)²` neighbourhood (`k = dilate`); points
    /// outside the grid are dropped.
    pub fn mark(&mut self, x: f64, y: f64, dilate: usize) {
        if let Some((i, j)) = self.index(x, y) {
            let (i0, j0) = (i.saturating_sub(dilate), j.saturating_sub(dilate));
            let (i1, j1) = ((i + dilate).min(self.nx - 1), (j + dilate).min(self.ny - 1));
            for jj in j0..=j1 {
                for ii in i0..=i1 {
                    self.cells[jj * self.nx + ii] = 1;
                }
            }
        }
    }

    /// Number of occupied cells.
    pub fn occupied_count(&self) -> usize {
        self.cells.iter().filter(|&&c| c != 0).count()
    }
}
