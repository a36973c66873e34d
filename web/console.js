// The console page: reads the API with the token the user gives (kept in this tab only), follows the
// server-sent event stream (reconnecting with backoff, from the last event seen), redraws only what an
// event changed, and sends reviews and run control; buttons a role may not use are disabled.
'use strict';
const $ = (id) => document.getElementById(id);
let token = sessionStorage.getItem('mend-token') || '';
let streaming = null;
let lastSeq = 0;  // the last trace event shown: a reconnected stream starts after it
let reviewsWaiting = -1;
let backoff = 1000;  // the wait before the stream is reconnected

function api(path, options = {}) {
  const headers = Object.assign({ Authorization: 'Bearer ' + token }, options.headers || {});
  return fetch(path, Object.assign({}, options, { headers }));
}

// What a refusal says, from the one error body {ok: false, error: {kind, message, where?, fix?}, diagnostics}.
function refusal(body, res) {
  const e = body.error || {};
  return (e.message || res.statusText) + (e.fix ? ' (' + e.fix + ')' : '');
}

async function json(path, options) {
  const res = await api(path, options);
  const body = await res.json().catch(() => ({}));
  if (!res.ok) throw new Error(refusal(body, res));
  return body;
}

// One line per change a proposal's recovery makes, from each procedure's diff.
function diffLines(recovery) {
  const lines = [];
  const s = (x) => Number(x).toFixed(1) + ' s';
  for (const d of recovery ? recovery.procedures : []) {
    for (const n of d.added_nodes)
      lines.push('+ ' + n.path + ' (' + n.type + ', position ' + n.position + (n.agent ? ', ' + n.agent + ' ' + s(n.duration || 0) : '') + ')');
    for (const m of d.agent_models) lines.push('+ model ' + m.task + ': ' + m.agent + ' ' + s(m.duration));
    for (const a of d.agent_states) lines.push('~ agent ' + a.agent + ': ' + a.from + ' -> ' + a.to + (a.until !== undefined ? ' until ' + a.until : ''));
  }
  return lines;
}

// What approving a proposal would do to the plan in force.
function effectText(p) {
  if (!p.recovery) return 'it would not apply: ' + (p.recovery_error ? p.recovery_error.message : '?');
  return 'plan makespan ' + p.recovery.nominal_makespan.toFixed(1) + ' s -> ' + p.recovery.makespan.toFixed(1) + ' s';
}

// The status line, and the last refusal beside it (kept until the next action succeeds).
function say(text, bad) {
  if (bad) $('error').textContent = text;
  else $('status').textContent = text;
}

// The server says what each node is to the run (original, failed, undo, redo, recovery).
function added(node) {
  return node.role === 'undo' || node.role === 'redo' || node.role === 'recovery';
}

function drawTree(node, into) {
  if (!node.children) {
    const div = document.createElement('div');
    div.className = 'task ' + node.status + ' role-' + node.role + (added(node) ? ' added' : '');
    div.dataset.task = node.id;
    div.dataset.role = node.role;
    div.textContent = label(node.id, node.status, node.role);
    into.appendChild(div);
    return;
  }
  const details = document.createElement('details');
  details.open = added(node) || node.children.some((c) => c.status === 'running' || c.status === 'failed');
  const summary = document.createElement('summary');
  summary.textContent = node.id + ' [' + node.kind + ']' + (node.role !== 'original' ? ' (' + node.role + ')' : '');
  if (added(node)) summary.className = 'added';
  details.appendChild(summary);
  node.children.forEach((c) => drawTree(c, details));
  into.appendChild(details);
}

function label(id, status, role) {
  return id + ' (' + status + (role && role !== 'original' ? ', ' + role : '') + ')';
}

// A task started, ended or failed: only its line changes.
function markTask(name, status) {
  const div = document.querySelector('#tree .task[data-task="' + CSS.escape(name) + '"]');
  if (!div) return;
  div.classList.remove('pending', 'running', 'done', 'failed');
  div.classList.add(status);
  div.textContent = label(name, status, div.dataset.role);
}

async function drawCell() {
  const cell = await json('/api/cell');
  $('tree').textContent = '';
  drawTree(cell.tree, $('tree'));
}

async function drawGantt() {
  const gantt = await api('/api/gantt.svg');
  if (gantt.ok) $('gantt').innerHTML = await gantt.text();
}

// Redraws at most once per `ms` however many events ask for it.
function throttled(draw, ms) {
  let timer = null;
  return () => {
    if (timer) return;
    timer = setTimeout(() => { timer = null; draw().catch((e) => say(e.message, true)); }, ms);
  };
}
const ganttSoon = throttled(drawGantt, 1000);

async function refresh() {
  try {
    await drawCell();
    await drawGantt();
    await drawInbox();
  } catch (e) {
    say(e.message, true);
  }
}

function button(text, className, onclick) {
  const b = document.createElement('button');
  b.textContent = text;
  b.className = className;
  b.onclick = onclick;
  return b;
}

// The ids of the reviews on show: a waiting review never changes, so the inbox is rebuilt only when one
// arrives or is decided, and an edit in progress survives the stream's redraws.
let inboxShown = null;
let myRole = '';

async function drawInbox() {
  const { reviews } = await json('/api/reviews');
  const waiting = reviews.filter((r) => r.state === 'waiting');
  const shown = waiting.map((r) => r.id).join(',');
  if (shown === inboxShown) return;
  inboxShown = shown;
  $('compare').hidden = true;
  const box = $('inbox');
  box.textContent = '';
  if (waiting.length === 0) {
    box.innerHTML = '<p class="quiet">no procedure waiting</p>';
    return;
  }
  for (const r of waiting) {
    const div = document.createElement('div');
    div.className = 'review';
    div.dataset.review = r.id;
    const title = document.createElement('div');
    title.textContent = 'Contingency ' + r.contingency.name + ', score ' + r.score.toFixed(2);
    const code = document.createElement('pre');
    code.className = 'code';
    code.textContent = r.code;
    const effect = document.createElement('div');
    effect.className = 'effect';
    effect.textContent = effectText(r);
    const diff = document.createElement('pre');
    diff.className = 'diff';
    diff.textContent = diffLines(r.recovery).join('\n');
    const notes = document.createElement('ul');
    r.notes.forEach((n) => { const li = document.createElement('li'); li.textContent = n; notes.appendChild(li); });
    // Plausibility findings against the cell's own ranges: the expert weighs them before approving.
    (r.implausible || []).forEach((n) => {
      const li = document.createElement('li');
      li.className = 'implausible error';
      li.textContent = 'WARNING: ' + n;
      notes.appendChild(li);
    });
    const findings = document.createElement('ul');
    findings.className = 'findings error';
    const approve = button('Approve', 'approve', () => decide(r.id, 'approve'));
    const reject = button('Reject', 'reject', () => decide(r.id, 'reject', prompt('Why is it rejected?') || ''));
    // Editing turns the code into a text box; the server checks the changed version before approving it.
    const edit = button('Edit', 'edit', () => {
      const text = document.createElement('textarea');
      text.className = 'edit-code';
      text.rows = 14;
      text.wrap = 'off';  // code lines stay whole
      text.value = r.code;
      code.replaceWith(text);
      const send = button('Approve edit', 'approve-edit', () => sendEdit(r.id, text.value, findings));
      const cancel = button('Cancel', 'cancel', () => {
        text.replaceWith(code);
        send.remove();
        cancel.remove();
        findings.textContent = '';
        approve.hidden = edit.hidden = false;
      });
      approve.hidden = edit.hidden = true;
      div.insertBefore(cancel, findings);
      div.insertBefore(send, cancel);
    });
    const wide = button('Side by side', 'compare', () => compare(r, effect.textContent));
    for (const b of [approve, edit, reject]) b.dataset.role = 'expert';
    div.append(title, effect, wide, code, diff, notes, approve, edit, reject, findings);
    box.appendChild(div);
  }
  allowRole(myRole);
}

// The proposal over the plan pane: its code beside what it changes, and the makespan before and after.
function compare(r, effect) {
  $('compare-title').textContent = 'Proposal ' + r.id + ' for ' + r.contingency.name + ' (score ' + r.score.toFixed(2) + ')';
  $('compare-effect').textContent = effect;
  $('compare-code').textContent = r.code;
  $('compare-diff').textContent = diffLines(r.recovery).join('\n');
  $('compare').hidden = false;
}

async function sendEdit(id, code, findings) {
  try {
    const res = await api('/api/reviews/' + id + '/edit', { method: 'POST', body: JSON.stringify({ code }) });
    const body = await res.json().catch(() => ({}));
    findings.textContent = '';
    if (!res.ok) {
      say(refusal(body, res), true);
      for (const d of body.diagnostics || []) {
        const li = document.createElement('li');
        li.textContent = 'line ' + d.line + ':' + d.column + ': ' + d.message + (d.hint ? ' (' + d.hint + ')' : '');
        findings.appendChild(li);
      }
      return;
    }
    $('error').textContent = '';
    await drawInbox();
  } catch (e) {
    say(e.message, true);
  }
}

async function decide(id, verdict, reason) {
  try {
    await json('/api/reviews/' + id + '/' + verdict, { method: 'POST', body: JSON.stringify(reason ? { reason } : {}) });
    $('error').textContent = '';
    await drawInbox();
  } catch (e) {
    say(e.message, true);
  }
}

function showStatus(s) {
  $('instruct').hidden = !s.instruction_wanted;
  $('wanted').textContent = s.instruction_wanted ? 'No procedure was accepted for ' + s.instruction_wanted + ': write an instruction.' : '';
  const m = s.plan_makespan === null ? '-' : s.plan_makespan.toFixed(1) + ' s';
  say(s.phase + ' | t ' + s.now.toFixed(1) + ' s | tasks ' + s.tasks_done + '/' + s.tasks_total + ' | plan ' + m +
      (s.reviews_waiting ? ' | ' + s.reviews_waiting + ' waiting for review' : '') + (s.outcome ? ' | ' + s.outcome : ''));
}

function logEvent(e) {
  const li = document.createElement('li');
  li.textContent = e.t.toFixed(1) + ' ' + e.event + (e.task ? ' ' + e.task : '') + (e.agent ? ' @' + e.agent : '') +
    (e.detail ? ': ' + e.detail : '');
  $('log').appendChild(li);
  $('log').scrollTop = $('log').scrollHeight;
}

// What each trace event changes on the page, and nothing more: a task's line (and the chart's progress,
// at most once a second), or after a re-plan the tree and the plan in force.
function onTrace(e) {
  lastSeq = e.seq;
  logEvent(e);
  if (e.event === 'start') markTask(e.task, 'running');
  else if (e.event === 'done') markTask(e.task, 'done');
  else if (e.event === 'failed') markTask(e.task, 'failed');
  if (e.event === 'replan') {
    drawCell().catch((err) => say(err.message, true));
    drawGantt().catch((err) => say(err.message, true));
  } else if (['start', 'done', 'failed'].includes(e.event)) {
    ganttSoon();
  }
}

// The inbox is read again only when the number of waiting reviews changes.
function onStatus(s) {
  showStatus(s);
  if (s.reviews_waiting !== reviewsWaiting) {
    reviewsWaiting = s.reviews_waiting;
    drawInbox().catch((e) => say(e.message, true));
  }
}

// The event stream, read with fetch so that the token goes in a header, not in the address. It resumes
// after the last event seen; a lost stream is reconnected after 1 s, 2 s, 4 s ... up to 30 s, and the wait
// starts again at 1 s once events flow.
async function readStream(signal) {
  const res = await api('/api/stream?since=' + lastSeq, { signal });
  if (res.status === 401 || res.status === 403) throw Object.assign(new Error('the stream was refused: ' + res.status), { final: true });
  if (!res.ok) throw new Error('the stream was refused: ' + res.status);
  $('link').textContent = 'live';
  const reader = res.body.getReader();
  const decoder = new TextDecoder();
  let buffer = '';
  for (;;) {
    const { value, done } = await reader.read();
    if (done) return;
    backoff = 1000;
    buffer += decoder.decode(value, { stream: true });
    let cut;
    while ((cut = buffer.indexOf('\n\n')) >= 0) {
      const block = buffer.slice(0, cut);
      buffer = buffer.slice(cut + 2);
      const kind = (block.match(/^event: (.*)$/m) || [])[1];
      const data = JSON.parse((block.match(/^data: (.*)$/m) || [])[1] || 'null');
      if (kind === 'trace') onTrace(data);
      else if (kind === 'status') onStatus(data);
    }
  }
}

async function follow() {
  if (streaming) streaming.abort();
  const mine = new AbortController();
  streaming = mine;
  while (!mine.signal.aborted) {
    try {
      await readStream(mine.signal);
    } catch (e) {
      if (mine.signal.aborted) return;
      if (e.final) { say(e.message, true); $('link').textContent = 'disconnected'; return; }
    }
    if (mine.signal.aborted) return;
    $('link').textContent = 'reconnecting in ' + Math.round(backoff / 1000) + ' s';
    await new Promise((resolve) => setTimeout(resolve, backoff));
    backoff = Math.min(backoff * 2, 30000);
    // What the stream missed meanwhile: a re-plan, a review.
    if (!mine.signal.aborted) await refresh();
  }
}

async function control(what) {
  try {
    showStatus(await json('/api/run/' + what, { method: 'POST' }));
    $('error').textContent = '';
  } catch (e) {
    say(e.message, true);
  }
}

// Buttons marked with a role are enabled only for a token of that role (the server checks it anyway).
function allowRole(role) {
  document.querySelectorAll('[data-role]').forEach((b) => {
    b.disabled = b.dataset.role !== role;
    b.title = b.disabled ? 'needs the ' + b.dataset.role + ' role' : '';
  });
}

async function connect() {
  token = $('token').value || token;
  sessionStorage.setItem('mend-token', token);
  try {
    const me = await json('/api/me');
    myRole = me.role;
    allowRole(me.role);
    showStatus(await json('/api/status'));
    $('error').textContent = '';
    $('log').textContent = '';
    lastSeq = 0;
    reviewsWaiting = -1;
    inboxShown = null;
    await refresh();
    follow();
  } catch (e) {
    say(e.message, true);
  }
}

$('connect').onclick = connect;
$('compare-close').onclick = () => { $('compare').hidden = true; };
$('start').onclick = () => control('start');
$('pause').onclick = () => control('pause');
$('resume').onclick = () => control('resume');
$('stop').onclick = () => {
  if (confirm('Stop the run? It ends here (a logged run can be resumed with mend serve --resume).')) control('stop');
};
$('search').onsubmit = async (ev) => {
  ev.preventDefault();
  try {
    const { matches } = await json('/api/repository?q=' + encodeURIComponent($('query').value));
    $('found').textContent = '';
    for (const m of matches) {
      const d = document.createElement('details');
      const s = document.createElement('summary');
      s.textContent = 'entry ' + m.entry.id + ': ' + (m.entry.contingency.name || m.entry.name) + ' (' + m.score.toFixed(2) + ')';
      const pre = document.createElement('pre');
      pre.textContent = m.entry.code;
      d.append(s, pre);
      $('found').appendChild(d);
    }
  } catch (e) {
    say(e.message, true);
  }
};
$('instruct').onsubmit = async (ev) => {
  ev.preventDefault();
  try {
    await json('/api/instruction', { method: 'POST', body: JSON.stringify({ text: $('instruction').value }) });
    $('instruction').value = '';
    $('error').textContent = '';
  } catch (e) {
    say(e.message, true);
  }
};
if (token) { $('token').value = token; connect(); }
