// Colours shared by the field, the plots and the timeline (the page's CSS has the same theme).

const ROBOTS = ["#4f9dff", "#43c979", "#e46fd3", "#f0c14b", "#46cfd0", "#a98bff", "#ff7b6b", "#9fd356"];

/** The colour of robot `id` (ids from 1). */
export function robotColor(id) {
  return ROBOTS[(((id - 1) % ROBOTS.length) + ROBOTS.length) % ROBOTS.length];
}

export const COLORS = {
  canvas: "#14171c",
  fieldSurface: "#18211d",
  fieldLine: "#3f5a4b",
  grid: "rgba(255,255,255,0.05)",
  axis: "rgba(255,255,255,0.13)",
  wall: "#3b414d",
  obstacle: "#3a4050",
  obstacleEdge: "#6c7489",
  ball: "#ff8f2e",
  ballEdge: "#ffd3a8",
  robotEdge: "#0d0f12",
  heading: "#ffffff",
  robotText: "#0d0f12",
  leader: "#ffd24a",
  collision: "#ff4d4d",
  label: "#aab2c0",
  track: "#2e6f4c",
  follow: "#3a5896",
  plotAxis: "#8b93a1",
  plotGrid: "rgba(255,255,255,0.07)",
  plotRef: "#8b93a1",
  merged: "#ffb347",
};
