//! GL_POINT_BIT, GL_LINE_BIT, GL_POLYGON_BIT (§3.3–3.5). STUB: the raster helper replaces this.

#[derive(Clone, Debug, Default)]
pub struct PointState {}
#[derive(Clone, Debug, Default)]
pub struct LineState {}
#[derive(Clone, Debug, Default)]
pub struct PolygonState {}
