// The rating page of `harmon study serve`. Text from the server is shown with textContent only.
"use strict";
const $ = (id) => document.getElementById(id);
let rater = "";
let token = "";
let study = null;
let remaining = [];

function el(tag, props = {}, children = []) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(props)) {
    if (key === "text") node.textContent = value;
    else node.setAttribute(key, value);
  }
  for (const child of children) node.appendChild(child);
  return node;
}

async function getJson(url) {
  const reply = await fetch(url, { headers: { Accept: "application/json" } });
  const body = await reply.json();
  if (!reply.ok) throw new Error(body.error || reply.statusText);
  return body;
}

async function postJson(url, value, headers = {}) {
  const reply = await fetch(url, {
    method: "POST",
    headers: { "Content-Type": "application/json", ...headers },
    body: JSON.stringify(value),
  });
  const body = await reply.json();
  return { ok: reply.ok, status: reply.status, body };
}

// A rater's token is kept in this browser: coming back with the same name continues there.
async function tokenFor(name) {
  const key = `harmon-study-token:${name}`;
  const kept = window.localStorage.getItem(key);
  if (kept) return kept;
  const reply = await postJson("/api/raters", { rater: name });
  if (!reply.ok) throw new Error(reply.body.error || `error ${reply.status}`);
  window.localStorage.setItem(key, reply.body.token);
  return reply.body.token;
}

function showProgress(progress) {
  $("progress").textContent = `${rater}: ${progress.answered} / ${progress.items} answered`;
  remaining = progress.remaining;
}

function showItem() {
  if (remaining.length === 0) {
    $("item").hidden = true;
    $("done").hidden = false;
    return;
  }
  const item = study.items.find((i) => i.id === remaining[0]);
  $("text").textContent = item.text;
  $("message").textContent = "";
  const clips = $("clips");
  clips.replaceChildren();
  for (const clip of item.clips) {
    const box = el("div", { class: "clip", "data-clip": clip.clip }, [
      el("h2", { text: `Video ${clip.label}` }),
      el("video", { src: clip.video, controls: "", loop: "", muted: "", autoplay: "", playsinline: "", preload: "auto" }),
    ]);
    for (const aspect of study.aspects) {
      const input = el("input", { type: "checkbox", name: aspect.key, "data-aspect": aspect.key });
      box.appendChild(el("label", {}, [input, document.createTextNode(` ${aspect.label} match`)]));
    }
    const best = el("input", { type: "checkbox", name: "best", "data-best": "1" });
    box.appendChild(el("label", { class: "best" }, [best, document.createTextNode(" fits the description best")]));
    clips.appendChild(box);
  }
  $("item").dataset.item = item.id;
  $("item").hidden = false;
}

async function submit() {
  const scores = {};
  const best = [];
  for (const box of document.querySelectorAll(".clip")) {
    const marks = {};
    for (const input of box.querySelectorAll("input[data-aspect]")) marks[input.dataset.aspect] = input.checked;
    scores[box.dataset.clip] = marks;
    if (box.querySelector("input[data-best]").checked) best.push(box.dataset.clip);
  }
  if (best.length === 0) {
    $("message").textContent = "Tick at least one video that fits the description best.";
    return;
  }
  $("submit").disabled = true;
  try {
    const answer = { rater, item: $("item").dataset.item, scores, best };
    const reply = await postJson("/api/answers", answer, { Authorization: `Bearer ${token}` });
    if (!reply.ok) throw new Error(reply.body.error || `error ${reply.status}`);
    showProgress(reply.body.progress);
    showItem();
  } catch (err) {
    $("message").textContent = `Not saved: ${err.message}`;
  } finally {
    $("submit").disabled = false;
  }
}

async function start(event) {
  event.preventDefault();
  rater = $("rater").value.trim();
  if (!rater) return;
  try {
    token = await tokenFor(rater);
    const query = `rater=${encodeURIComponent(rater)}`;
    study = await getJson(`/api/study?${query}`);
    showProgress(await getJson(`/api/progress?${query}`));
    $("start").hidden = true;
    showItem();
  } catch (err) {
    $("start-message").textContent = err.message;
  }
}

$("start-form").addEventListener("submit", start);
$("submit").addEventListener("click", submit);
