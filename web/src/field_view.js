// Draws the field on a canvas: walls, disc and box obstacles, trails, the leader's search path,
// detours, NMPFC plans, each robot's estimate of the ball with its 2-sigma covariance ellipse,
// the ball's truth, the robots with heading, mode and leader, and collisions as they happen.
// World coordinates are metres, x right and y up. What was drawn last is in `drawn` for tests.
import { robotColor, COLORS } from "./palette.js";

const FLASH_MS = 2500;
const SIGMA = 2; // ellipse radius in standard deviations

/** The axes of the covariance ellipse {xx, xy, yy}: semi-axes a >= b [m] and angle [rad]. */
export function ellipseAxes(c, k = SIGMA) {
  const tr = c.xx + c.yy;
  const det = c.xx * c.yy - c.xy * c.xy;
  const disc = Math.sqrt(Math.max((tr * tr) / 4 - det, 0));
  const l1 = Math.max(tr / 2 + disc, 0);
  const l2 = Math.max(tr / 2 - disc, 0);
  const angle = 0.5 * Math.atan2(2 * c.xy, c.xx - c.yy);
  return { a: k * Math.sqrt(l1), b: k * Math.sqrt(l2), angle };
}

export class FieldView {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext("2d");
    this.params = null; // the plant's parameters, when the graph channel gave them
    this.bounds = null; // world box kept in view when the field size is not known
    this.drawn = { robots: [], ball: null, t: 0 };
    this.draws = 0;
    this.size = { w: 0, h: 0, dpr: 1 };
    new ResizeObserver(() => this.#resize()).observe(canvas.parentElement);
    this.#resize();
  }

  setPlantParams(p) {
    this.params = p;
  }

  #resize() {
    const host = this.canvas.parentElement;
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(host.clientWidth, 10);
    const h = Math.max(host.clientHeight, 10);
    this.canvas.width = Math.round(w * dpr);
    this.canvas.height = Math.round(h * dpr);
    this.canvas.style.width = `${w}px`;
    this.canvas.style.height = `${h}px`;
    this.size = { w, h, dpr };
    this.dirty = true;
  }

  /** The world box to show: the field and its walls, or everything seen so far. */
  #worldBox(world) {
    const p = this.params;
    if (p && p.field_length && p.field_width) {
      const m = (p.walls ? p.wall_thickness ?? 0.5 : 0) + 0.3;
      return { x0: -p.field_length / 2 - m, x1: p.field_length / 2 + m, y0: -p.field_width / 2 - m, y1: p.field_width / 2 + m };
    }
    const pts = [];
    for (const r of world.robots.values()) pts.push(r.pose);
    if (world.ball?.present) pts.push(world.ball.position);
    for (const d of world.discs) pts.push({ x: d.center.x - d.radius, y: d.center.y - d.radius }, { x: d.center.x + d.radius, y: d.center.y + d.radius });
    for (const b of world.boxes) pts.push(b.center);
    for (const tr of world.trails.values()) for (let i = 0; i < tr.x.length; i += 10) if (!Number.isNaN(tr.x[i])) pts.push({ x: tr.x[i], y: tr.y[i] });
    for (const p of world.paths.values()) for (const q of p.points ?? []) pts.push(q);
    if (!pts.length) return { x0: -6, x1: 6, y0: -4, y1: 4 };
    let b = this.bounds ?? { x0: Infinity, x1: -Infinity, y0: Infinity, y1: -Infinity };
    for (const q of pts) b = { x0: Math.min(b.x0, q.x - 1), x1: Math.max(b.x1, q.x + 1), y0: Math.min(b.y0, q.y - 1), y1: Math.max(b.y1, q.y + 1) };
    this.bounds = b;
    return b;
  }

  #transform(box) {
    const { w, h } = this.size;
    const pad = 16;
    const k = Math.min((w - 2 * pad) / (box.x1 - box.x0), (h - 2 * pad) / (box.y1 - box.y0));
    const cx = (box.x0 + box.x1) / 2;
    const cy = (box.y0 + box.y1) / 2;
    return { k, ox: w / 2 - cx * k, oy: h / 2 + cy * k };
  }

  /** Redraws everything from `world`. */
  draw(world) {
    const { ctx } = this;
    const { w, h, dpr } = this.size;
    const tf = this.#transform(this.#worldBox(world));
    this.tf = tf;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = COLORS.canvas;
    ctx.fillRect(0, 0, w, h);
    // World frame: metres, y up.
    ctx.setTransform(dpr * tf.k, 0, 0, -dpr * tf.k, dpr * tf.ox, dpr * tf.oy);
    this.px = 1 / tf.k; // one screen pixel in metres
    this.#field();
    this.#grid(world);
    this.#obstacles(world);
    this.#trails(world);
    this.#paths(world);
    this.#plans(world);
    this.#estimates(world);
    this.#ball(world);
    const robots = this.#robots(world);
    this.#collisions(world);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    this.#labels(world, robots, tf);
    this.#scaleBar(tf);
    this.drawn = {
      t: world.t,
      robots: robots.map((r) => ({ id: r.id, x: r.pose.x, y: r.pose.y, theta: r.pose.theta, px: tf.ox + r.pose.x * tf.k, py: tf.oy - r.pose.y * tf.k })),
      ball: world.ball?.present ? { x: world.ball.position.x, y: world.ball.position.y } : null,
    };
    this.draws++;
  }

  #field() {
    const p = this.params;
    if (!p || !p.field_length) return;
    const { ctx } = this;
    const L = p.field_length / 2;
    const W = p.field_width / 2;
    ctx.fillStyle = COLORS.fieldSurface;
    ctx.fillRect(-L, -W, 2 * L, 2 * W);
    if (p.walls) {
      const t = p.wall_thickness ?? 0.5;
      ctx.fillStyle = COLORS.wall;
      ctx.fillRect(-L - t, -W - t, 2 * L + 2 * t, t);
      ctx.fillRect(-L - t, W, 2 * L + 2 * t, t);
      ctx.fillRect(-L - t, -W, t, 2 * W);
      ctx.fillRect(L, -W, t, 2 * W);
    }
    ctx.strokeStyle = COLORS.fieldLine;
    ctx.lineWidth = 1.5 * this.px;
    ctx.strokeRect(-L, -W, 2 * L, 2 * W);
  }

  #grid(world) {
    const { ctx } = this;
    const p = this.params;
    const box = p && p.field_length ? { x0: -p.field_length / 2, x1: p.field_length / 2, y0: -p.field_width / 2, y1: p.field_width / 2 } : this.bounds;
    if (!box) return;
    ctx.strokeStyle = COLORS.grid;
    ctx.lineWidth = this.px;
    ctx.beginPath();
    for (let x = Math.ceil(box.x0); x <= box.x1; x++) {
      ctx.moveTo(x, box.y0);
      ctx.lineTo(x, box.y1);
    }
    for (let y = Math.ceil(box.y0); y <= box.y1; y++) {
      ctx.moveTo(box.x0, y);
      ctx.lineTo(box.x1, y);
    }
    ctx.stroke();
    ctx.strokeStyle = COLORS.axis;
    ctx.beginPath();
    ctx.moveTo(box.x0, 0);
    ctx.lineTo(box.x1, 0);
    ctx.moveTo(0, box.y0);
    ctx.lineTo(0, box.y1);
    ctx.stroke();
  }

  #obstacles(world) {
    const { ctx } = this;
    ctx.fillStyle = COLORS.obstacle;
    ctx.strokeStyle = COLORS.obstacleEdge;
    ctx.lineWidth = 1.2 * this.px;
    for (const d of world.discs) {
      ctx.beginPath();
      ctx.arc(d.center.x, d.center.y, d.radius, 0, 2 * Math.PI);
      ctx.fill();
      ctx.stroke();
    }
    for (const b of world.boxes) {
      ctx.save();
      ctx.translate(b.center.x, b.center.y);
      ctx.rotate(b.theta);
      ctx.fillRect(-b.size_x / 2, -b.size_y / 2, b.size_x, b.size_y);
      ctx.strokeRect(-b.size_x / 2, -b.size_y / 2, b.size_x, b.size_y);
      ctx.restore();
    }
  }

  #trails(world) {
    const { ctx } = this;
    ctx.lineWidth = 1.3 * this.px;
    ctx.globalAlpha = 0.45;
    for (const [id, tr] of world.trails) {
      if (tr.x.length < 2) continue;
      ctx.strokeStyle = robotColor(id);
      ctx.beginPath();
      let pen = false; // a NaN point breaks the trail (a seek)
      for (let i = 0; i < tr.x.length; i++) {
        if (Number.isNaN(tr.x[i])) pen = false;
        else if (pen) ctx.lineTo(tr.x[i], tr.y[i]);
        else {
          ctx.moveTo(tr.x[i], tr.y[i]);
          pen = true;
        }
      }
      const r = world.robots.get(id);
      if (r && pen) ctx.lineTo(r.pose.x, r.pose.y);
      ctx.stroke();
    }
    ctx.globalAlpha = 1;
  }

  /** The searching leader's path and waypoint, and active detours. */
  #paths(world) {
    const { ctx } = this;
    ctx.lineWidth = 1.2 * this.px;
    ctx.setLineDash([6 * this.px, 5 * this.px]);
    for (const [id, p] of world.paths) {
      const m = world.modes.get(id);
      if (!p.points?.length || !(m && m.formation === 1 && m.leader_id === id)) continue;
      ctx.strokeStyle = robotColor(id);
      ctx.globalAlpha = 0.8;
      ctx.beginPath();
      p.points.forEach((q, i) => (i ? ctx.lineTo(q.x, q.y) : ctx.moveTo(q.x, q.y)));
      ctx.stroke();
      const wp = world.waypoints.get(id);
      if (wp) this.#diamond(wp.position, 5 * this.px, robotColor(id));
    }
    ctx.setLineDash([2 * this.px, 4 * this.px]);
    ctx.lineWidth = 1.6 * this.px;
    for (const [id, d] of world.detours) {
      const r = world.robots.get(id);
      if (!d.active || !r) continue;
      ctx.strokeStyle = robotColor(id);
      ctx.globalAlpha = 0.9;
      ctx.beginPath();
      ctx.moveTo(r.pose.x, r.pose.y);
      ctx.lineTo(d.waypoint.x, d.waypoint.y);
      ctx.lineTo(d.goal.x, d.goal.y);
      ctx.stroke();
      this.#diamond(d.waypoint, 4 * this.px, robotColor(id));
    }
    ctx.setLineDash([]);
    ctx.globalAlpha = 1;
  }

  #diamond(p, s, color) {
    const { ctx } = this;
    ctx.fillStyle = color;
    ctx.beginPath();
    ctx.moveTo(p.x, p.y + s);
    ctx.lineTo(p.x + s, p.y);
    ctx.lineTo(p.x, p.y - s);
    ctx.lineTo(p.x - s, p.y);
    ctx.closePath();
    ctx.fill();
  }

  /** Each NMPFC's predicted trajectory over its horizon. */
  #plans(world) {
    const { ctx } = this;
    ctx.lineWidth = 2 * this.px;
    for (const [id, p] of world.plans) {
      const tr = p.trajectory ?? [];
      if (tr.length < 2) continue;
      ctx.strokeStyle = robotColor(id);
      ctx.fillStyle = robotColor(id);
      ctx.globalAlpha = 0.9;
      ctx.beginPath();
      tr.forEach((q, i) => (i ? ctx.lineTo(q.x, q.y) : ctx.moveTo(q.x, q.y)));
      ctx.stroke();
      for (const q of tr) {
        ctx.beginPath();
        ctx.arc(q.x, q.y, 1.8 * this.px, 0, 2 * Math.PI);
        ctx.fill();
      }
    }
    ctx.globalAlpha = 1;
  }

  /** Each robot's estimate of the ball: a cross and its covariance ellipse; its line of sight. */
  #estimates(world) {
    const { ctx } = this;
    for (const [id, o] of world.observations) {
      const r = world.robots.get(id);
      if (!o.visible || !r) continue;
      ctx.strokeStyle = robotColor(id);
      ctx.globalAlpha = 0.22;
      ctx.lineWidth = this.px;
      ctx.beginPath();
      ctx.moveTo(r.pose.x, r.pose.y);
      ctx.lineTo(o.position.x, o.position.y);
      ctx.stroke();
    }
    ctx.globalAlpha = 1;
    for (const [id, e] of world.estimates) {
      const color = robotColor(id);
      const { a, b, angle } = ellipseAxes(e.covariance);
      ctx.strokeStyle = color;
      ctx.lineWidth = 1.4 * this.px;
      ctx.globalAlpha = e.visible ? 0.95 : 0.4;
      ctx.setLineDash(e.visible ? [] : [4 * this.px, 4 * this.px]);
      if (a > 0 && isFinite(a)) {
        ctx.beginPath();
        ctx.ellipse(e.position.x, e.position.y, Math.max(a, this.px), Math.max(b, this.px), angle, 0, 2 * Math.PI);
        if (e.visible) {
          ctx.fillStyle = color;
          ctx.globalAlpha = 0.22;
          ctx.fill();
          ctx.globalAlpha = 0.95;
        }
        ctx.stroke();
      }
      ctx.setLineDash([]);
      const s = 4 * this.px;
      ctx.beginPath();
      ctx.moveTo(e.position.x - s, e.position.y - s);
      ctx.lineTo(e.position.x + s, e.position.y + s);
      ctx.moveTo(e.position.x - s, e.position.y + s);
      ctx.lineTo(e.position.x + s, e.position.y - s);
      ctx.stroke();
    }
    ctx.globalAlpha = 1;
  }

  #ball(world) {
    const b = world.ball;
    if (!b || !b.present) return;
    const { ctx } = this;
    const r = Math.max(this.params?.ball_radius ?? 0.11, 3 * this.px);
    ctx.fillStyle = COLORS.ball;
    ctx.strokeStyle = COLORS.ballEdge;
    ctx.lineWidth = 1.2 * this.px;
    ctx.beginPath();
    ctx.arc(b.position.x, b.position.y, r, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
    const v = b.velocity;
    if (Math.hypot(v.x, v.y) > 0.05) {
      ctx.strokeStyle = COLORS.ball;
      ctx.lineWidth = 1.5 * this.px;
      ctx.beginPath();
      ctx.moveTo(b.position.x, b.position.y);
      ctx.lineTo(b.position.x + 0.5 * v.x, b.position.y + 0.5 * v.y);
      ctx.stroke();
    }
  }

  #robots(world) {
    const { ctx } = this;
    const radius = this.params?.robot_radius ?? 0.25;
    const leaders = world.leaders();
    const list = [...world.robots.values()].sort((a, b) => a.id - b.id);
    for (const r of list) {
      const { x, y, theta } = r.pose;
      const color = robotColor(r.id);
      if (leaders.has(r.id)) {
        ctx.strokeStyle = COLORS.leader;
        ctx.lineWidth = 3 * this.px;
        ctx.beginPath();
        ctx.arc(x, y, radius + 5 * this.px, 0, 2 * Math.PI);
        ctx.stroke();
      }
      ctx.fillStyle = color;
      ctx.globalAlpha = 0.9;
      ctx.beginPath();
      ctx.arc(x, y, radius, 0, 2 * Math.PI);
      ctx.fill();
      ctx.globalAlpha = 1;
      ctx.strokeStyle = COLORS.robotEdge;
      ctx.lineWidth = 1.5 * this.px;
      ctx.stroke();
      ctx.strokeStyle = COLORS.heading;
      ctx.lineWidth = 2.5 * this.px;
      ctx.beginPath();
      ctx.moveTo(x, y);
      ctx.lineTo(x + radius * Math.cos(theta), y + radius * Math.sin(theta));
      ctx.stroke();
    }
    return list;
  }

  #collisions(world) {
    const { ctx } = this;
    const now = performance.now();
    const simNow = world.t / 1e9;
    for (const c of world.collisions) {
      const age = now - c.wall;
      if (age > FLASH_MS || simNow - c.t > 3) continue;
      const f = age / FLASH_MS;
      ctx.strokeStyle = COLORS.collision;
      ctx.globalAlpha = 1 - f;
      ctx.lineWidth = 3 * this.px;
      ctx.beginPath();
      ctx.arc(c.x, c.y, 0.3 + 0.6 * f, 0, 2 * Math.PI);
      ctx.stroke();
    }
    ctx.globalAlpha = 1;
  }

  /** Robot ids and modes, in screen pixels. */
  #labels(world, robots, tf) {
    const { ctx } = this;
    const radius = this.params?.robot_radius ?? 0.25;
    ctx.textAlign = "center";
    for (const r of robots) {
      const sx = tf.ox + r.pose.x * tf.k;
      const sy = tf.oy - r.pose.y * tf.k;
      ctx.font = "600 11px system-ui, sans-serif";
      ctx.fillStyle = COLORS.robotText;
      ctx.fillText(String(r.id), sx, sy + 4);
      const m = world.modes.get(r.id);
      if (!m) continue;
      const label = m.formation === 1 ? (m.leader_id === r.id ? "leader" : `follow ${m.leader_id}`) : "track";
      ctx.font = "11px system-ui, sans-serif";
      ctx.fillStyle = COLORS.label;
      ctx.fillText(label, sx, sy + radius * tf.k + 14);
    }
    ctx.textAlign = "start";
  }

  #scaleBar(tf) {
    const { ctx } = this;
    const { h } = this.size;
    const x = 14;
    const y = h - 14;
    ctx.strokeStyle = COLORS.label;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(x, y);
    ctx.lineTo(x + tf.k, y);
    ctx.moveTo(x, y - 4);
    ctx.lineTo(x, y + 1);
    ctx.moveTo(x + tf.k, y - 4);
    ctx.lineTo(x + tf.k, y + 1);
    ctx.stroke();
    ctx.fillStyle = COLORS.label;
    ctx.font = "11px system-ui, sans-serif";
    ctx.fillText("1 m", x + tf.k + 6, y + 4);
  }
}
