// Training progress as a live chart: the well-learned fraction of each
// module's state-action pairs over simulated hours, one line per module.
const COLOURS = ['#6d4c41', '#1e88e5', '#43a047', '#fb8c00'];

export class TrainingChart {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.points = [];  // {h, wl: {module: fraction}}
  }
  add(t) {
    const last = this.points[this.points.length - 1];
    if (last && last.h === t.sim_hours) return;
    this.points.push({ h: t.sim_hours, wl: t.well_learned });
    if (this.points.length > 2000) this.points.splice(0, this.points.length - 2000);
  }
  draw() {
    const { ctx, canvas } = this;
    const m = 40, w = canvas.width - 2 * m, h = canvas.height - 2 * m;
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    ctx.strokeStyle = '#888';
    ctx.strokeRect(m, m, w, h);
    ctx.fillStyle = '#222';
    ctx.font = '12px system-ui';
    ctx.fillText('well learned', 4, m - 8);
    ctx.fillText('1', m - 12, m + 4);
    ctx.fillText('0', m - 12, m + h);
    if (this.points.length === 0) return;
    const hmax = Math.max(this.points[this.points.length - 1].h, 1e-6);
    ctx.fillText(`${hmax.toFixed(2)} h simulated`, m + w - 110, m + h + 16);
    const modules = Object.keys(this.points[0].wl);
    modules.forEach((mod, k) => {
      ctx.strokeStyle = COLOURS[k % COLOURS.length];
      ctx.lineWidth = 2;
      ctx.beginPath();
      this.points.forEach((p, i) => {
        const x = m + (p.h / hmax) * w, y = m + h - p.wl[mod] * h;
        if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
      });
      ctx.stroke();
      ctx.fillStyle = ctx.strokeStyle;
      ctx.fillText(mod, m + 8 + 120 * k, m + 14);
    });
  }
}
