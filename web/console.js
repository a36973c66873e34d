// The console page: reads the API with the token the user gives (kept in this tab only), follows the
// server-sent event stream, redraws the plan, the tree and the inbox, and sends reviews and run control.
'use strict';
const $ = (id) => document.getElementById(id);
let token = sessionStorage.getItem('mend-token') || '';
let streaming = null;

function api(path, options = {}) {
  const headers = Object.assign({ Authorization: 'Bearer ' + token }, options.headers || {});
  return fetch(path, Object.assign({}, options, { headers }));
}

async function json(path, options) {
  const res = await api(path, options);
  const body = await res.json().catch(() => ({}));
  if (!res.ok) throw new Error((body.error || res.statusText) + (body.fix ? ' (' + body.fix + ')' : ''));
  return body;
}

// The status line, and the last refusal beside it (kept until the next action succeeds).
function say(text, bad) {
  if (bad) $('error').textContent = text;
  else $('status').textContent = text;
}

function added(id) {
  return /^(contingency-|handling-|recovery-|redo-|undo-)/.test(id);
}

function drawTree(node, into) {
  if (!node.children) {
    const div = document.createElement('div');
    div.className = 'task ' + node.status + (added(node.id) ? ' added' : '');
    div.textContent = node.id + ' (' + node.status + ')';
    into.appendChild(div);
    return;
  }
  const details = document.createElement('details');
  details.open = added(node.id) || node.children.some((c) => c.status === 'running' || c.status === 'failed');
  const summary = document.createElement('summary');
  summary.textContent = node.id + ' [' + node.kind + ']';
  if (added(node.id)) summary.className = 'added';
  details.appendChild(summary);
  node.children.forEach((c) => drawTree(c, details));
  into.appendChild(details);
}

async function refresh() {
  try {
    const cell = await json('/api/cell');
    $('tree').textContent = '';
    drawTree(cell.tree, $('tree'));
    const gantt = await api('/api/gantt.svg');
    if (gantt.ok) $('gantt').innerHTML = await gantt.text();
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
    title.textContent = 'Contingency ' + r.contingency + ', score ' + r.score.toFixed(2);
    const code = document.createElement('pre');
    code.className = 'code';
    code.textContent = r.code;
    const effect = document.createElement('div');
    effect.className = 'effect';
    effect.textContent = r.makespan_after === null
      ? 'it would not apply: ' + (r.preview_problem || '?')
      : 'plan makespan ' + r.makespan_before.toFixed(1) + ' s -> ' + r.makespan_after.toFixed(1) + ' s';
    const diff = document.createElement('pre');
    diff.className = 'diff';
    diff.textContent = r.diff.join('\n');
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
    div.append(title, effect, wide, code, diff, notes, approve, edit, reject, findings);
    box.appendChild(div);
  }
}

// The proposal over the plan pane: its code beside what it changes, and the makespan before and after.
function compare(r, effect) {
  $('compare-title').textContent = 'Proposal ' + r.id + ' for ' + r.contingency + ' (score ' + r.score.toFixed(2) + ')';
  $('compare-effect').textContent = effect;
  $('compare-code').textContent = r.code;
  $('compare-diff').textContent = r.diff.join('\n');
  $('compare').hidden = false;
}

async function sendEdit(id, code, findings) {
  try {
    const res = await api('/api/reviews/' + id + '/edit', { method: 'POST', body: JSON.stringify({ code }) });
    const body = await res.json().catch(() => ({}));
    findings.textContent = '';
    if (!res.ok) {
      say((body.error || res.statusText) + (body.fix ? ' (' + body.fix + ')' : ''), true);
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

// The event stream, read with fetch so that the token goes in a header, not in the address.
async function follow() {
  if (streaming) streaming.abort();
  streaming = new AbortController();
  const res = await api('/api/stream', { signal: streaming.signal });
  if (!res.ok) { say('the stream was refused: ' + res.status, true); return; }
  const reader = res.body.getReader();
  const decoder = new TextDecoder();
  let buffer = '';
  let redraw = null;
  for (;;) {
    const { value, done } = await reader.read();
    if (done) break;
    buffer += decoder.decode(value, { stream: true });
    let cut;
    while ((cut = buffer.indexOf('\n\n')) >= 0) {
      const block = buffer.slice(0, cut);
      buffer = buffer.slice(cut + 2);
      const kind = (block.match(/^event: (.*)$/m) || [])[1];
      const data = JSON.parse((block.match(/^data: (.*)$/m) || [])[1] || 'null');
      if (kind === 'trace') {
        logEvent(data);
        if (!['start', 'done'].includes(data.event)) refresh();
      } else if (kind === 'status') {
        showStatus(data);
        if (data.reviews_waiting) drawInbox();
        clearTimeout(redraw);
        redraw = setTimeout(refresh, 1000);
      }
    }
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

async function connect() {
  token = $('token').value || token;
  sessionStorage.setItem('mend-token', token);
  try {
    showStatus(await json('/api/status'));
    $('error').textContent = '';
    $('log').textContent = '';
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
$('search').onsubmit = async (ev) => {
  ev.preventDefault();
  try {
    const { entries } = await json('/api/repository?q=' + encodeURIComponent($('query').value));
    $('found').textContent = '';
    for (const e of entries) {
      const d = document.createElement('details');
      const s = document.createElement('summary');
      s.textContent = 'entry ' + e.id + ': ' + e.contingency + ' (' + e.score.toFixed(2) + ')';
      const pre = document.createElement('pre');
      pre.textContent = e.code;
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
