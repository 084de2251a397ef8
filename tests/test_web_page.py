"""The search page in headless Chromium against a real server: upload, search, click through."""

from __future__ import annotations

import os
import shutil
import zipfile
from pathlib import Path

import pytest

from live_server import LiveServer, mesh_bytes, sample_shapes

SMALL = {"target_voxels": 2000, "k_max": 60}
CHROMIUM_FLAGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",  # software WebGL for the 3D views
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]


def _chromium() -> str:
    for name in ("chromium", "chromium-browser", "google-chrome"):
        found = shutil.which(name)
        if found:
            return found
    pytest.skip("no Chromium found: install Debian's 'chromium' package (.ci/run does)")


@pytest.fixture
def browser_page():
    executable = _chromium()
    playwright = pytest.importorskip("playwright.sync_api", reason="pip install playwright")
    with playwright.sync_playwright() as driver:
        browser = driver.chromium.launch(executable_path=executable, args=CHROMIUM_FLAGS)
        page = browser.new_page(viewport={"width": 1280, "height": 1000})
        yield page
        browser.close()


def _mesh_files(folder: Path) -> dict[str, Path]:
    shapes = sample_shapes()
    paths = {}
    for name in ("torus", "box", "blob", "capsule"):
        paths[name] = folder / f"{name}.stl"
        paths[name].write_bytes(mesh_bytes(shapes[name]))
    bad = folder / "broken.stl"
    bad.write_bytes(b"this is not a mesh")
    paths["broken"] = bad
    return paths


def _card_titles(page) -> list[str]:
    return page.locator(".card .card-title").all_inner_texts()


def test_upload_search_and_click_through_in_a_browser(server, browser_page, tmp_path) -> None:
    import httpx

    httpx.post(f"{server.url}/v1/collections", json={"name": "web", "config": SMALL})
    files = _mesh_files(tmp_path)
    page = browser_page
    page.goto(f"{server.url}/?collection=web")
    page.wait_for_selector("body[data-ready=true]")
    assert page.locator("#collection").input_value() == "web"

    page.click("[data-tab=add]")
    uploads = [str(files[name]) for name in ("torus", "box", "blob", "capsule")]
    page.set_input_files("#add-files", uploads)
    page.wait_for_function(
        "document.querySelectorAll('.job[data-state=succeeded]').length === 4", timeout=120_000
    )

    page.click("[data-tab=search]")
    page.set_input_files("#query-file", str(files["torus"]))
    page.wait_for_selector(".card", timeout=60_000)
    titles = _card_titles(page)
    assert titles[0] == "torus.stl" and sorted(titles) == sorted(Path(u).name for u in uploads)
    distances = [float(d.split()[1]) for d in page.locator(".card-distance").all_inner_texts()]
    assert distances[0] == 0 and distances == sorted(distances)
    thumbnails = page.locator(".card img")
    page.wait_for_function(
        "[...document.querySelectorAll('.card img')].every(i => i.complete && i.naturalWidth > 0)"
    )
    assert thumbnails.count() == 4

    page.locator(".card", has_text="box.stl").click()  # search like the box
    page.wait_for_function(
        "document.querySelector('.card .card-title').textContent === 'box.stl'", timeout=30_000
    )
    assert _card_titles(page)[0] == "box.stl"
    page.wait_for_function("document.querySelector('#selected-name').textContent === 'box.stl'")
    page.wait_for_timeout(500)  # let the 3D views draw a frame
    shot = tmp_path / "page.png"
    page.screenshot(path=str(shot), full_page=True)
    assert shot.stat().st_size > 20_000
    target = os.environ.get("VHKS_SCREENSHOT_DIR")
    if target:
        shutil.copy(shot, Path(target) / "search-page.png")

    page.set_input_files("#query-file", str(files["broken"]))
    page.wait_for_selector("#error:not([hidden])")
    assert "invalid_mesh" in page.locator("#error").inner_text()

    archive = tmp_path / "more.zip"
    with zipfile.ZipFile(archive, "w") as bundle:
        bundle.writestr("cylinder.stl", mesh_bytes(sample_shapes()["cylinder"]))
        bundle.writestr("broken.stl", b"not a mesh either")
    page.click("[data-tab=add]")
    page.set_input_files("#add-files", str(archive))
    page.wait_for_selector(".job[data-state=failed]:has-text('broken.stl')")
    page.wait_for_function(
        "document.querySelectorAll('.job[data-state=succeeded]').length === 5", timeout=60_000
    )
    failed = page.locator(".job[data-state=failed]", has_text="broken.stl").inner_text()
    assert "failed: the stl scene holds no triangle mesh" in failed  # the API's message


def test_the_page_talks_to_another_origin_through_cors(server, browser_page, tmp_path) -> None:
    import httpx

    remote = LiveServer(tmp_path / "remote", {"VHKS_CORS_ORIGINS": server.url}).start()
    try:
        httpx.post(f"{remote.url}/v1/collections", json={"name": "remote-only", "config": SMALL})
        page = browser_page
        page.goto(f"{server.url}/?api={remote.url}&collection=remote-only")
        options = "[...document.querySelectorAll('#collection option')]"
        page.wait_for_function(f"{options}.some(o => o.value === 'remote-only')")
        page.click("[data-tab=add]")
        box = tmp_path / "box.stl"
        box.write_bytes(mesh_bytes(sample_shapes()["box"]))
        page.set_input_files("#add-files", str(box))
        page.wait_for_selector(".job[data-state=succeeded]", timeout=60_000)
    finally:
        remote.stop()
    assert httpx.get(f"{server.url}/v1/collections/remote-only").status_code == 404


def test_the_api_docs_render_from_the_service_alone(server, browser_page) -> None:
    blocked = []
    browser_page.route(
        "**/*",
        lambda route: (
            route.continue_()
            if route.request.url.startswith(server.url)
            else (blocked.append(route.request.url), route.abort())
        ),
    )
    browser_page.goto(f"{server.url}/docs")
    browser_page.wait_for_selector(".opblock", timeout=20_000)
    assert browser_page.locator(".opblock").count() >= 20
    assert blocked == []  # nothing was fetched from elsewhere


def test_a_fresh_page_shows_the_stored_shapes_and_a_tile_becomes_the_query(
    server, browser_page, tmp_path
) -> None:
    import httpx

    httpx.post(f"{server.url}/v1/collections", json={"name": "grid", "config": SMALL})
    files = _mesh_files(tmp_path)
    for name in ("box", "torus", "blob"):
        reply = httpx.post(
            f"{server.url}/v1/collections/grid/shapes?wait=true",
            files={"file": (f"{name}.stl", files[name].read_bytes())},
            timeout=120,
        )
        assert reply.status_code == 201, reply.text
    page = browser_page
    page.goto(f"{server.url}/?collection=grid&tiles=2")  # two per page of the grid
    page.wait_for_selector(".tile")
    assert page.locator(".tile").count() == 2 and page.locator("#stored-more").is_visible()
    page.click("#stored-more")
    page.wait_for_function("document.querySelectorAll('.tile').length === 3")
    assert page.locator("#stored-more").is_hidden()

    page.locator(".tile", has_text="torus.stl").click()
    page.wait_for_function("document.querySelector('#query-name').textContent === 'torus.stl'")
    page.wait_for_function(
        "document.querySelector('.card .card-title')?.textContent === 'torus.stl'", timeout=30_000
    )
    page.set_input_files("#query-file", str(files["broken"]))
    page.wait_for_selector("#error:not([hidden])")
    assert page.locator(".card").count() == 0  # the old results are gone with the bad query
    assert page.locator(".tile").count() == 3  # the collection is still shown
