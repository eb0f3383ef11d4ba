// The learned utilities on the field (thesis Fig. 7.5): each state of a
// robot rod is a square at that rod, in its band and y-region, coloured by
// its utility (−1 red … +1 green); opponent states sit at the opponent's
// rods. A click picks the state nearest to it.
export class PolicyView {
  constructor(canvas, tableView, states) {
    // tableView draws on this same canvas
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.view = tableView;
    this.states = states;
    this.size = 9;
    this.selected = -1;
  }
  // where state i is drawn (px)
  at(i) {
    const s = this.states[i];
    const col = s.slot % 3, row = Math.floor(s.slot / 3);
    return [this.view.px(s.x) + (col - 1) * (this.size + 1), this.view.py(s.y) + (row - 1) * (this.size + 1)];
  }
  colour(u) {
    const v = Math.max(-1, Math.min(1, u));
    const r = v < 0 ? 220 : Math.round(220 * (1 - v)), g = v > 0 ? 190 : Math.round(190 * (1 + v));
    return `rgb(${r},${g},60)`;
  }
  draw(policy) {
    const { ctx } = this;
    ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
    this.view.field();
    this.view.rods(null, false);
    this.view.rods(null, true);
    if (!policy || !policy.has_table) {
      ctx.fillStyle = '#fff';
      ctx.font = '16px system-ui';
      ctx.fillText('a baseline plays: no learned utilities', 20, 30);
      return;
    }
    this.states.forEach((s, i) => {
      const [x, y] = this.at(i);
      ctx.fillStyle = this.colour(policy.utility[i]);
      ctx.fillRect(x - this.size / 2, y - this.size / 2, this.size, this.size);
      if (i === this.selected) {
        ctx.strokeStyle = '#fff';
        ctx.lineWidth = 2;
        ctx.strokeRect(x - this.size / 2 - 2, y - this.size / 2 - 2, this.size + 4, this.size + 4);
      }
    });
  }
  // where the state named `name` is drawn (px; tests)
  placeOf(name) { return this.at(this.states.findIndex((s) => s.name === name)); }
  // the state under a click (canvas px), or −1
  pick(px, py) {
    let best = -1, dist = Infinity;
    this.states.forEach((s, i) => {
      const [x, y] = this.at(i);
      const d = Math.hypot(x - px, y - py);
      if (d < dist) { dist = d; best = i; }
    });
    return dist <= this.size ? best : -1;
  }
}
