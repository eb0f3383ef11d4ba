// The operator console's page: the table live from the server's snapshot
// stream (Server-Sent Events), the learned policy, training progress and the
// controls. The control token comes from the address's fragment (#token=...),
// which the browser never sends over the network.
import { TableView } from './table_view.js';
import { PolicyView } from './policy_view.js';
import { TrainingChart } from './training_chart.js';

const $ = (id) => document.getElementById(id);
const token = new URLSearchParams(location.hash.slice(1)).get('token') || '';

// what the page has drawn, for the browser test and the header
const stats = { snapshots: 0, frames: 0, fps: 0, drawMs: 0, lastCycle: -1, ball: null, trueBall: null, policies: 0 };
window.kickerConsole = stats;

let info = null, latest = null, drawn = null, policy = null, tableView = null, policyView = null;
const chart = new TrainingChart($('training'));

async function control(body) {
  const answer = $('answer');
  answer.className = '';
  answer.textContent = `${body.command} …`;
  try {
    const res = await fetch('/api/control', {
      method: 'POST',
      headers: { 'Content-Type': 'application/json', 'X-Kicker-Token': token },
      body: JSON.stringify(body),
    });
    const j = await res.json();
    answer.className = res.ok ? '' : 'error';
    answer.textContent = res.ok ? `${body.command}: ${JSON.stringify(j)}` : `${body.command} refused (${res.status}): ${j.error}`;
    return { status: res.status, body: j };
  } catch (e) {
    answer.className = 'error';
    answer.textContent = `${body.command}: ${e}`;
    return { status: 0, body: { error: String(e) } };
  }
}
window.kickerControl = control;

function setupControls() {
  const sel = $('opponent-select');
  for (const o of info.opponents) sel.add(new Option(o, o));
  $('dribble-form').textContent = info.dribble_form;
  const forms = $('dribble-select');
  const label = { combined: 'Combined-Dribble', single: 'Single-Dribble' };
  for (const f of info.dribble_forms) forms.add(new Option(label[f] || f, f));
  forms.value = info.dribble_form;
  const games = $('game-select'), rods = $('game-rod');
  for (const g of info.games) games.add(new Option(g, g));
  for (const r of info.rods) rods.add(new Option(r, r));
  rods.value = 'defender';
  const offered = new Set(info.controls);
  const wire = (id, command, body = () => ({})) => {
    const b = $(id);
    b.disabled = !offered.has(command);
    b.title = b.disabled ? `not offered by kicker ${info.command}` : '';
    b.addEventListener('click', () => control({ command, ...body() }));
  };
  wire('opponent-set', 'opponent', () => ({ opponent: sel.value }));
  wire('pause', 'pause');
  wire('resume', 'resume');
  wire('end', 'stop');
  wire('iterate', 'iterate_offline');
  wire('save', 'save_table', () => ($('save-file').value ? { file: $('save-file').value } : {}));
  wire('dribble-set', 'dribble', () => ({ form: forms.value }));
  wire('game-start', 'game', () => ({ game: games.value, rod: rods.value, trials: Number($('game-trials').value) }));
  sel.disabled = !offered.has('opponent');
  forms.disabled = !offered.has('dribble');
  games.disabled = rods.disabled = $('game-trials').disabled = !offered.has('game');
}

function showFacts(s) {
  $('time').textContent = `${s.t.toFixed(2)} s, cycle ${s.cycle}${s.paused ? ' (stopped)' : ''}`;
  $('goals').textContent = `${s.goals[0]} : ${s.goals[1]} (perceived)`;
  $('referee').textContent = s.referee ? `referee ${s.referee[0]} : ${s.referee[1]}` : '';
  $('mode').textContent = s.mode;
  const d = s.decision;
  $('decision').textContent = d.state ? `${d.state} → ${d.action} at ${d.t.toFixed(2)} s` : '–';
  $('module').textContent = d.module || '–';
  $('safety').textContent = `${s.safety.state} (${s.safety.cause})`;
  $('opponent').textContent = s.opponent || '–';
  if (s.dribble) $('dribble-form').textContent = s.dribble;
  const g = s.game;
  if (g) {
    const outcomes = Object.entries(g.outcomes).map(([k, n]) => `${k} ${n}`).join(', ');
    $('game').textContent = `${g.game} on the ${g.rod}: ${g.done} of ${g.asked} trials${g.active ? ' (playing)' : ', done'}; ` +
      `${g.successes} successes of ${g.trials} played${g.not_started ? `, ${g.not_started} not started` : ''}` +
      (outcomes ? `; ${outcomes}` : '');
  }
  $('counts').textContent = `${s.counts.decisions} decisions, ${s.counts.transitions} transitions, ${s.counts.kicks} kicks`;
  const list = $('events');
  list.replaceChildren(...s.events.slice().reverse().map((e) => {
    const li = document.createElement('li');
    const what = e.type === 'goal' ? `goal for ${e.for}`
      : e.type === 'safety' ? `safety ${e.from} → ${e.to} (${e.cause})`
      : e.type === 'decision' ? `${e.state} → ${e.action}` : e.type;
    li.textContent = `${e.t.toFixed(2)} s  ${what}`;
    return li;
  }));
}

// frames drawn with a new snapshot, per second (the page's update rate)
let counted = 0, since = performance.now();
function frame(now) {
  if (latest && latest !== drawn) {
    counted++;
    drawn = latest;
    const t0 = performance.now();
    tableView.draw(drawn);
    showFacts(drawn);
    stats.drawMs += performance.now() - t0;  // the time spent drawing, summed
    stats.frames++;
    stats.lastCycle = drawn.cycle;
    stats.ball = drawn.ball;
    stats.trueBall = drawn.true_ball || null;
  }
  if (now - since >= 1000) {
    stats.fps = (counted * 1000) / (now - since);
    $('fps').textContent = `${stats.fps.toFixed(0)} updates/s`;
    counted = 0;
    since = now;
  }
  requestAnimationFrame(frame);
}

async function showState(i) {
  policyView.selected = i;
  policyView.draw(policy);
  const name = info.states[i].name;
  const res = await fetch(`/api/state?state=${encodeURIComponent(name)}`);
  const j = await res.json();
  const box = $('state-detail');
  if (!res.ok) { box.textContent = j.error; return; }
  const rows = j.actions.map((a) => `<tr><td>${a.action}${a.action === j.policy ? ' ★' : ''}</td><td>${a.q.toFixed(3)}</td>` +
    `<td>${a.count}</td><td>${a.next.map((n) => `${n.state} ${(100 * n.p).toFixed(0)} %`).join(', ')}</td></tr>`).join('');
  box.innerHTML = `<p><b>${j.state}</b> U = ${j.utility !== undefined ? j.utility.toFixed(3) : '–'}</p>` +
    `<table><tr><th>action</th><th>Q</th><th>n</th><th>learned transitions</th></tr>${rows}</table>`;
}

function showTraining(t) {
  if (!t.active) return;
  $('training-section').hidden = false;
  const eta = t.eta_seconds === null ? '–' : `${Math.round(t.eta_seconds)} s`;
  $('training-facts').textContent = `${t.phase}: ${t.transitions} transitions, ${t.sim_hours.toFixed(3)} h simulated` +
    ` of ${t.target_hours.toFixed(3)}, goals ${t.goals[0]} : ${t.goals[1]}, ${t.rate.toFixed(1)}× real time, ETA ${eta}`;
  chart.add(t);
  chart.draw();
}

function connect() {
  const es = new EventSource('/api/stream');
  es.addEventListener('open', () => { $('link').textContent = 'live'; $('link').className = 'badge ok'; });
  es.addEventListener('error', () => { $('link').textContent = 'reconnecting'; $('link').className = 'badge bad'; });
  es.addEventListener('snapshot', (ev) => {
    latest = JSON.parse(ev.data);
    stats.snapshots++;
  });
  es.addEventListener('policy', (ev) => {
    policy = JSON.parse(ev.data);
    stats.policies++;
    policyView.draw(policy);
  });
  es.addEventListener('training', (ev) => showTraining(JSON.parse(ev.data)));
}

async function main() {
  info = await (await fetch('/api/info')).json();
  $('what').textContent = `kicker ${info.command} · ${info.player}`;
  tableView = new TableView($('table'), info.table);
  policyView = new PolicyView($('policy'), new TableView($('policy'), info.table), info.states);
  policyView.draw(null);
  window.kickerTableView = tableView;
  window.kickerPolicyView = policyView;
  $('policy').addEventListener('click', (ev) => {
    const r = ev.target.getBoundingClientRect();
    const sx = ev.target.width / r.width, sy = ev.target.height / r.height;
    const i = policyView.pick((ev.clientX - r.left) * sx, (ev.clientY - r.top) * sy);
    if (i >= 0) showState(i);
  });
  setupControls();
  connect();
  requestAnimationFrame(frame);
}

main();
