// The vhks search page: query by file, ranked cards, 3D views, uploads with job progress.
import { Api } from "./api.js";
import { Viewer } from "./viewer.js";

const params = new URLSearchParams(window.location.search);
// The API key lives in this tab's session storage, never in the URL (logs, history).
const KEY_STORAGE = "vhks.apiKey";
const api = new Api(params.get("api") || "", sessionStorage.getItem(KEY_STORAGE) || "");
const RESULTS = 12;
const TILES = Number(params.get("tiles")) || 24; // stored shapes per page of the grid
const ARCHIVE = /\.(zip|tar|tgz|tar\.gz|tar\.bz2|tar\.xz)$/i;
const $ = (selector) => document.querySelector(selector);

const state = {
  collection: params.get("collection") || "default",
  viewers: {},
  storedCursor: null,
};

function askForKey() {
  $("#key-label").hidden = false;
  $("#api-key").focus();
}

function showError(error) {
  if (error.code === "unauthorized") askForKey();
  const banner = $("#error");
  const code = error.code ? ` (${error.code})` : "";
  banner.textContent = `${error.message}${code}`;
  banner.hidden = false;
}

function clearError() {
  $("#error").hidden = true;
}

function setStatus(text) {
  $("#status").textContent = text;
}

function viewer(name) {
  if (!(name in state.viewers)) {
    try {
      state.viewers[name] = new Viewer($(`#${name}-view`));
    } catch (error) {
      state.viewers[name] = null;
      $(`#${name}-view`).textContent = "3D view unavailable (no WebGL)";
    }
  }
  return state.viewers[name];
}

function extension(name) {
  const match = /\.([a-z0-9]+)$/i.exec(name);
  return match ? match[1].toLowerCase() : "";
}

async function loadCollections() {
  const picker = $("#collection");
  const { items } = await api.collections();
  picker.replaceChildren(
    ...items.map((c) => {
      const option = document.createElement("option");
      option.value = c.name;
      option.textContent = `${c.name} (${c.counts.indexed} indexed)`;
      return option;
    }),
  );
  if (!items.some((c) => c.name === state.collection) && items.length) {
    state.collection = items[0].name;
  }
  picker.value = state.collection;
}

// ---- search --------------------------------------------------------------

async function searchByFile(file) {
  clearError();
  setStatus(`describing ${file.name}…`);
  $("#query-name").textContent = file.name;
  const query = viewer("query");
  if (query) query.show(await file.arrayBuffer(), extension(file.name)).catch(() => {});
  try {
    const reply = await api.searchByFile(state.collection, file, RESULTS);
    showResults(reply, `query ${file.name}`);
  } catch (error) {
    $("#results").replaceChildren(); // the old results were not for this query
    showError(error);
    setStatus("");
  }
}

async function searchByShape(hit) {
  clearError();
  setStatus(`searching like ${hit.name}…`);
  showQueryShape(hit);
  selectResult(hit);
  try {
    const reply = await api.searchByShape(state.collection, hit.id, RESULTS);
    showResults(reply, `shape ${hit.name}`);
  } catch (error) {
    showError(error);
  }
}

function showResults(reply, label) {
  const cards = reply.results.map(card);
  $("#results").replaceChildren(...cards);
  const ms = reply.timings.total_ms ? ` in ${reply.timings.total_ms.toFixed(0)} ms` : "";
  setStatus(`${reply.results.length} results for ${label}${ms}`);
}

function card(hit, rank) {
  const item = document.createElement("button");
  item.className = "card";
  item.dataset.shapeId = hit.id;
  item.dataset.rank = rank + 1;
  const image = document.createElement("img");
  image.src = api.thumbnailUrl(state.collection, hit.id);
  image.alt = hit.name;
  image.loading = "lazy";
  const title = document.createElement("div");
  title.className = "card-title";
  title.textContent = hit.external_id ? `${hit.external_id} · ${hit.name}` : hit.name;
  const distance = document.createElement("div");
  distance.className = "card-distance";
  distance.textContent = `L1 ${hit.distance.toFixed(4)}`;
  const metadata = document.createElement("div");
  metadata.className = "card-metadata";
  metadata.textContent = Object.entries(hit.metadata)
    .map(([k, v]) => `${k}: ${typeof v === "object" ? JSON.stringify(v) : v}`)
    .join(" · ");
  item.append(image, title, distance, metadata);
  item.addEventListener("click", () => searchByShape(hit));
  return item;
}

// the shape searched by becomes the query: its name and its view in the query panel
async function showQueryShape(hit) {
  $("#query-name").textContent = label(hit);
  const query = viewer("query");
  if (!query) return;
  try {
    await query.show(await api.viewMesh(state.collection, hit.id), "ply");
  } catch (error) {
    showError(error);
  }
}

function label(hit) {
  return hit.external_id ? `${hit.external_id} · ${hit.name}` : hit.name;
}

// ---- the collection's shapes ---------------------------------------------------

async function loadStored(reset) {
  if (reset) {
    state.storedCursor = null;
    $("#stored-grid").replaceChildren();
  }
  const page = await api.shapes(state.collection, TILES, state.storedCursor);
  $("#stored-grid").append(...page.items.map(tile));
  state.storedCursor = page.next_cursor;
  $("#stored-more").hidden = !page.next_cursor;
  const shown = $("#stored-grid").children.length;
  $("#stored-count").textContent = page.items.length || shown ? `(${shown} shown)` : "(none yet)";
}

function tile(shape) {
  const item = document.createElement("button");
  item.className = "tile";
  item.dataset.shapeId = shape.id;
  const image = document.createElement("img");
  image.src = api.thumbnailUrl(state.collection, shape.id);
  image.alt = shape.name;
  image.loading = "lazy";
  const title = document.createElement("div");
  title.className = "card-title";
  title.textContent = label(shape);
  item.append(image, title);
  item.addEventListener("click", () => searchByShape(shape));
  return item;
}

async function selectResult(hit) {
  $("#selected-name").textContent = hit.external_id ? `${hit.external_id} · ${hit.name}` : hit.name;
  const selected = viewer("selected");
  if (!selected) return;
  try {
    await selected.show(await api.viewMesh(state.collection, hit.id), "ply");
  } catch (error) {
    showError(error);
  }
}

// ---- uploads ---------------------------------------------------------------

async function addFiles(files) {
  clearError();
  for (const file of files) {
    const row = jobRow(file.name);
    try {
      if (ARCHIVE.test(file.name)) {
        const reply = await api.uploadArchive(state.collection, file);
        row.remove();
        for (const item of reply.items) follow(jobRow(item.file), item.job);
        for (const rejected of reply.rejected) {
          fail(jobRow(rejected.file), rejected.error.message);
        }
      } else {
        const reply = await api.upload(state.collection, file);
        follow(row, reply.job);
      }
    } catch (error) {
      fail(row, error.message);
    }
  }
}

function jobRow(name) {
  const row = document.createElement("li");
  row.className = "job";
  row.innerHTML = `<span class="job-name"></span><span class="job-state">uploading</span>`;
  row.querySelector(".job-name").textContent = name;
  $("#jobs").prepend(row);
  return row;
}

function fail(row, message) {
  row.dataset.state = "failed";
  row.querySelector(".job-state").textContent = `failed: ${message}`;
}

async function follow(row, job) {
  while (job && (job.state === "queued" || job.state === "running")) {
    row.dataset.state = job.state;
    row.querySelector(".job-state").textContent = `${job.state}…`;
    await new Promise((resolve) => setTimeout(resolve, 400));
    try {
      job = await api.job(job.id);
    } catch (error) {
      fail(row, error.message);
      return;
    }
  }
  if (!job || job.state === "succeeded") {
    row.dataset.state = "succeeded";
    row.querySelector(".job-state").textContent = "indexed";
    loadCollections().catch(showError);
    loadStored(true).catch(showError);
  } else {
    fail(row, job.error ? job.error.message : "the job failed");
  }
}

// ---- wiring ----------------------------------------------------------------

function dropZone(zone, input, onFiles) {
  zone.addEventListener("click", () => input.click());
  input.addEventListener("change", () => {
    if (input.files.length) onFiles([...input.files]);
    input.value = "";
  });
  zone.addEventListener("dragover", (event) => {
    event.preventDefault();
    zone.classList.add("over");
  });
  zone.addEventListener("dragleave", () => zone.classList.remove("over"));
  zone.addEventListener("drop", (event) => {
    event.preventDefault();
    zone.classList.remove("over");
    if (event.dataTransfer.files.length) onFiles([...event.dataTransfer.files]);
  });
}

function showTab(name) {
  for (const tab of document.querySelectorAll("[data-tab]")) {
    tab.classList.toggle("active", tab.dataset.tab === name);
  }
  for (const panel of document.querySelectorAll("[data-panel]")) {
    panel.hidden = panel.dataset.panel !== name;
  }
}

function main() {
  for (const tab of document.querySelectorAll("[data-tab]")) {
    tab.addEventListener("click", () => showTab(tab.dataset.tab));
  }
  $("#api-key").addEventListener("change", (event) => {
    api.apiKey = event.target.value.trim();
    sessionStorage.setItem(KEY_STORAGE, api.apiKey);
    clearError();
  });
  if (api.apiKey) $("#key-label").hidden = false;
  $("#collection").addEventListener("change", (event) => {
    state.collection = event.target.value;
    $("#results").replaceChildren();
    setStatus("");
    loadStored(true).catch(showError);
  });
  $("#stored-more").addEventListener("click", () => loadStored(false).catch(showError));
  dropZone($("#query-drop"), $("#query-file"), (files) => searchByFile(files[0]));
  dropZone($("#add-drop"), $("#add-files"), addFiles);
  loadCollections()
    .then(() => loadStored(true))
    .catch(showError);
  document.body.dataset.ready = "true";
}

main();
