// The public REST API of the vhks service, as any integrator would call it.

export class ApiError extends Error {
  constructor(status, code, message, details) {
    super(message);
    this.status = status;
    this.code = code;
    this.details = details;
  }
}

export class Api {
  // base: "" for the page's own origin, or e.g. "http://127.0.0.1:8000" (CORS)
  constructor(base = "", apiKey = "") {
    this.base = base.replace(/\/$/, "");
    this.apiKey = apiKey;
  }

  url(path) {
    return `${this.base}${path}`;
  }

  async request(method, path, body) {
    const headers = {};
    if (this.apiKey && method !== "GET") headers.Authorization = `Bearer ${this.apiKey}`;
    let payload = body;
    if (body !== undefined && !(body instanceof FormData)) {
      headers["Content-Type"] = "application/json";
      payload = JSON.stringify(body);
    }
    let response;
    try {
      response = await fetch(this.url(path), { method, headers, body: payload });
    } catch (error) {
      throw new ApiError(0, "network_error", `cannot reach the service (${error.message})`);
    }
    const text = await response.text();
    const data = text ? safeJson(text) : null;
    if (!response.ok) {
      const error = data && data.error ? data.error : {};
      throw new ApiError(
        response.status,
        error.code || "http_error",
        error.message || `HTTP ${response.status}`,
        error.details,
      );
    }
    return data;
  }

  collections() {
    return this.request("GET", "/v1/collections");
  }

  searchByFile(collection, file, k) {
    const form = new FormData();
    form.append("file", file, file.name);
    return this.request("POST", `/v1/collections/${enc(collection)}/search?k=${k}`, form);
  }

  searchByShape(collection, shapeId, k) {
    return this.request("POST", `/v1/collections/${enc(collection)}/search`, {
      shape_id: shapeId,
      k,
    });
  }

  upload(collection, file) {
    const form = new FormData();
    form.append("file", file, file.name);
    return this.request("POST", `/v1/collections/${enc(collection)}/shapes`, form);
  }

  uploadArchive(collection, file) {
    const form = new FormData();
    form.append("file", file, file.name);
    return this.request("POST", `/v1/collections/${enc(collection)}/archives`, form);
  }

  job(id) {
    return this.request("GET", `/v1/jobs/${id}`);
  }

  shapes(collection, limit, cursor) {
    const query = new URLSearchParams({ state: "indexed", limit: String(limit) });
    if (cursor) query.set("cursor", cursor);
    return this.request("GET", `/v1/collections/${enc(collection)}/shapes?${query}`);
  }

  shape(collection, id) {
    return this.request("GET", `/v1/collections/${enc(collection)}/shapes/${id}`);
  }

  thumbnailUrl(collection, id) {
    return this.url(`/v1/collections/${enc(collection)}/shapes/${id}/thumbnail`);
  }

  async viewMesh(collection, id) {
    const response = await fetch(this.url(`/v1/collections/${enc(collection)}/shapes/${id}/view`));
    if (!response.ok) throw new ApiError(response.status, "view_unavailable", "no 3D view yet");
    return response.arrayBuffer();
  }
}

function enc(name) {
  return encodeURIComponent(name);
}

function safeJson(text) {
  try {
    return JSON.parse(text);
  } catch {
    return null;
  }
}
