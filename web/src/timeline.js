// The mode timeline under the plots: one lane per robot coloured by its mode (Track, Follow and
// whom it follows, the leader searching), the mode switches as ticks, collisions on a lane of
// their own; and the latest switches as text.
import { robotColor, COLORS } from "./palette.js";

const LANE = 14;
const GAP = 3;
const EVENTS_SHOWN = 4;

export class Timeline {
  constructor(canvas, list) {
    this.canvas = canvas;
    this.ctx = canvas.getContext("2d");
    this.list = list;
    this.shown = "";
    this.width = 0; // of the host, kept from its resizes (reading it per frame would lay out) [px]
    new ResizeObserver((entries) => (this.width = entries[0].contentRect.width)).observe(canvas.parentElement);
  }

  /** Draws `world`'s modes over the plots' time range `frame` ({left, width, t0, t1}). */
  draw(world, frame) {
    const ids = [...world.modeSegments.keys()].sort((a, b) => a - b);
    const lanes = ids.length + 1;
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(this.width, 10);
    const h = lanes * (LANE + GAP) + 4;
    if (this.canvas.width !== Math.round(w * dpr) || this.canvas.height !== Math.round(h * dpr)) {
      this.canvas.width = Math.round(w * dpr);
      this.canvas.height = Math.round(h * dpr);
      this.canvas.style.width = `${w}px`;
      this.canvas.style.height = `${h}px`;
    }
    const ctx = this.ctx;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, w, h);
    if (!frame) return;
    const tNow = world.t / 1e9;
    const X = (t) => frame.left + ((t - frame.t0) / (frame.t1 - frame.t0 || 1)) * frame.width;
    ctx.font = "10px system-ui, sans-serif";
    ctx.textBaseline = "middle";
    ids.forEach((id, lane) => {
      const y = 2 + lane * (LANE + GAP);
      ctx.fillStyle = robotColor(id);
      ctx.textAlign = "right";
      ctx.fillText(`R${id}`, frame.left - 6, y + LANE / 2);
      const seg = world.modeSegments.get(id);
      seg.forEach((s, i) => {
        const end = i + 1 < seg.length ? seg[i + 1].t : Math.max(tNow, s.t);
        const x0 = X(Math.max(s.t, frame.t0));
        const x1 = X(Math.min(end, frame.t1));
        if (x1 <= x0 || s.mode === null) return; // null: not known (the run was sought past it)
        ctx.fillStyle = s.mode === 1 ? COLORS.follow : COLORS.track;
        ctx.fillRect(x0, y, x1 - x0, LANE);
        const label = s.mode === 1 ? (s.leader === id ? "search (leader)" : `follow ${s.leader}`) : "track";
        if (x1 - x0 > ctx.measureText(label).width + 8) {
          ctx.fillStyle = "#e8ecf2";
          ctx.textAlign = "left";
          ctx.fillText(label, x0 + 4, y + LANE / 2);
        }
      });
      for (const s of world.switches) {
        if (s.robot_id !== id) continue;
        const x = X(s.time);
        ctx.fillStyle = "#ffffff";
        ctx.fillRect(x - 1, y - 1, 2, LANE + 2);
      }
    });
    const y = 2 + ids.length * (LANE + GAP);
    ctx.fillStyle = COLORS.label;
    ctx.textAlign = "right";
    ctx.fillText("hits", frame.left - 6, y + LANE / 2);
    ctx.fillStyle = "rgba(255,255,255,0.04)";
    ctx.fillRect(frame.left, y, frame.width, LANE);
    ctx.fillStyle = COLORS.collision;
    for (const c of world.collisions) {
      const x = X(c.t);
      ctx.beginPath();
      ctx.arc(x, y + LANE / 2, 3.5, 0, 2 * Math.PI);
      ctx.fill();
    }
    this.#events(world);
  }

  /** The latest mode switches as text (also for screen readers and find-in-page). */
  #events(world) {
    const last = world.switches.slice(-EVENTS_SHOWN).reverse();
    const key = `${world.switches.length}:${world.collisions.length}`;
    if (key === this.shown) return;
    this.shown = key;
    const name = (m) => (m === 1 ? "Follow" : "Track");
    this.list.replaceChildren(
      ...last.map((s) => {
        const li = document.createElement("li");
        li.dataset.robot = s.robot_id;
        const t = document.createElement("span");
        t.className = "ev-time";
        t.textContent = `${s.time.toFixed(2)} s`;
        const who = document.createElement("span");
        who.className = "ev-robot";
        who.style.color = robotColor(s.robot_id);
        who.textContent = `R${s.robot_id}`;
        const what = document.createElement("span");
        what.textContent = `${name(s.from)} → ${name(s.to)}${s.to === 1 ? ` (leader ${s.leader_id})` : ""}${s.reason ? `: ${s.reason}` : ""}`;
        li.append(t, who, what);
        return li;
      })
    );
    if (!last.length) {
      const li = document.createElement("li");
      li.className = "ev-none";
      li.textContent = "no mode switch yet";
      this.list.append(li);
    }
  }
}
