//! RAO tables at several forward speeds, interpolated in speed.

use super::rao::{C64, RaoError, RaoTable};

/// Tables of one vessel on a common (frequency, heading) grid at increasing speeds.
#[derive(Debug, Clone, PartialEq)]
pub struct RaoSpeeds {
    tables: Vec<RaoTable>,
}

impl RaoSpeeds {
    /// Sorts `tables` by speed; they must share their frequencies and headings and differ in
    /// speed.
    pub fn new(mut tables: Vec<RaoTable>) -> Result<Self, RaoError> {
        if tables.is_empty() {
            return Err(RaoError::Shape("no tables".into()));
        }
        tables.sort_by(|a, b| a.speed.total_cmp(&b.speed));
        let first = &tables[0];
        for t in &tables[1..] {
            if t.omega() != first.omega() || t.headings() != first.headings() {
                return Err(RaoError::Shape(format!(
                    "the table at {} m/s has another frequency or heading grid than the one at {} m/s",
                    t.speed, first.speed
                )));
            }
        }
        if let Some(w) = tables.windows(2).find(|w| w[1].speed <= w[0].speed) {
            return Err(RaoError::Axis(format!(
                "two tables at speed {} m/s",
                w[0].speed
            )));
        }
        Ok(Self { tables })
    }

    /// The speeds, m/s, increasing.
    pub fn speeds(&self) -> Vec<f64> {
        self.tables.iter().map(|t| t.speed).collect()
    }

    /// The table at `speed` (m/s): linear in Re and Im between the two nearest speeds, the end
    /// table outside the range.
    pub fn at_speed(&self, speed: f64) -> RaoTable {
        let n = self.tables.len();
        let i = self.tables.partition_point(|t| t.speed <= speed);
        if i == 0 || n == 1 {
            return self.tables[0].clone();
        }
        if i == n {
            return self.tables[n - 1].clone();
        }
        let (a, b) = (&self.tables[i - 1], &self.tables[i]);
        let t = (speed - a.speed) / (b.speed - a.speed);
        let (nw, nh) = (a.omega().len(), a.headings().len());
        let mut values = Vec::with_capacity(nw * nh);
        for h in 0..nh {
            for w in 0..nw {
                let (va, vb) = (
                    a.at(h, w).unwrap_or_default(),
                    b.at(h, w).unwrap_or_default(),
                );
                values.push(core::array::from_fn::<C64, 6, _>(|k| {
                    va[k] * (1.0 - t) + vb[k] * t
                }));
            }
        }
        // Same validated grid and finite blends of finite values: cannot be refused.
        RaoTable::new(
            a.omega().to_vec(),
            a.headings().to_vec(),
            values,
            speed,
            format!("{} (interpolated to {speed} m/s)", a.description),
        )
        .unwrap_or_else(|_| a.clone())
    }
}
