// The table from above (world frame: x along the table, the robot's goal on
// the left; y across). Draws the field, both teams' rods and figures, the
// ball as the robot sees it and, on the virtual table, the true ball.
export class TableView {
  constructor(canvas, table) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.t = table;
    const margin = 40;
    this.scale = Math.min((canvas.width - 2 * margin) / (table.length + 2 * table.goal_depth),
                          (canvas.height - 2 * margin) / table.width);
    this.cx = canvas.width / 2;
    this.cy = canvas.height / 2;
  }
  // world (m) → canvas (px)
  px(x) { return this.cx + x * this.scale; }
  py(y) { return this.cy - y * this.scale; }

  field() {
    const { ctx, t } = this;
    ctx.fillStyle = '#2e7d32';
    ctx.fillRect(this.px(-t.length / 2), this.py(t.width / 2), t.length * this.scale, t.width * this.scale);
    ctx.strokeStyle = 'rgba(255,255,255,.6)';
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(this.px(0), this.py(t.width / 2));
    ctx.lineTo(this.px(0), this.py(-t.width / 2));
    ctx.stroke();
    ctx.beginPath();
    ctx.arc(this.px(0), this.py(0), 0.1 * this.scale, 0, 2 * Math.PI);
    ctx.stroke();
    for (const side of [-1, 1]) {
      ctx.fillStyle = side < 0 ? '#1565c0' : '#c62828';  // the robot's goal, the opponent's
      const x = side < 0 ? -t.length / 2 - t.goal_depth : t.length / 2;
      ctx.fillRect(this.px(x), this.py(t.goal_width / 2), t.goal_depth * this.scale, t.goal_width * this.scale);
    }
  }

  // one team's rods: rods in the team's own frame (slide, angle); mirror for the opponent
  rods(rods, opponent) {
    const { ctx, t } = this;
    const sign = opponent ? -1 : 1;
    ctx.lineWidth = 3;
    t.rods.forEach((rod, i) => {
      const x = sign * rod.x;
      ctx.strokeStyle = 'rgba(200,200,200,.8)';
      ctx.beginPath();
      ctx.moveTo(this.px(x), this.py(t.width / 2));
      ctx.lineTo(this.px(x), this.py(-t.width / 2));
      ctx.stroke();
      if (!rods) return;
      const [slide, angle] = rods[i];
      for (let f = 0; f < rod.figures; f++) {
        const y = sign * ((f - 0.5 * (rod.figures - 1)) * rod.spacing + slide);
        // the foot seen from above: swung by the angle along x
        const swing = sign * Math.sin(angle) * 0.07;
        ctx.fillStyle = opponent ? '#e53935' : '#1e88e5';
        const w = t.figure_width * this.scale, h = Math.max(t.figure_thickness * this.scale, 4);
        ctx.fillRect(this.px(x) - h / 2, this.py(y) - w / 2, h, w);
        ctx.strokeStyle = opponent ? '#ffcdd2' : '#bbdefb';
        ctx.beginPath();
        ctx.moveTo(this.px(x), this.py(y));
        ctx.lineTo(this.px(x + swing), this.py(y));
        ctx.stroke();
      }
    });
  }

  ball(p, fill, stroke, size = 1) {
    if (!p) return;
    const { ctx, t } = this;
    ctx.beginPath();
    ctx.arc(this.px(p[0]), this.py(p[1]), size * Math.max(t.ball_radius * this.scale, 4), 0, 2 * Math.PI);
    if (fill) { ctx.fillStyle = fill; ctx.fill(); }
    if (stroke) { ctx.strokeStyle = stroke; ctx.lineWidth = 2; ctx.stroke(); }
  }

  // the colour drawn at a world point [x, y] (tests)
  colourAt(p) {
    const d = this.ctx.getImageData(Math.round(this.px(p[0])), Math.round(this.py(p[1])), 1, 1).data;
    return [d[0], d[1], d[2]];
  }

  draw(s) {
    const { ctx } = this;
    ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
    this.field();
    this.rods(s.rods, false);
    this.rods(s.opponent_rods, true);
    this.ball(s.ball, null, '#ffffff', 1.6);       // the ball the robot sees: a ring round it
    this.ball(s.true_ball, '#ffeb3b', '#795548');  // the true ball (virtual table), on top
    ctx.fillStyle = '#222';
    ctx.font = '13px system-ui';
    ctx.fillText(s.true_ball ? 'yellow: true ball · white ring: seen ball · blue: robot · red: opponent'
                             : 'white ring: seen ball · blue: robot · red: opponent', 10, this.canvas.height - 10);
  }
}
