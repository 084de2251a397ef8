// An interactive 3D view of a mesh (three.js, bundled: no network needed).
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import { OBJLoader } from "three/examples/jsm/loaders/OBJLoader.js";
import { PLYLoader } from "three/examples/jsm/loaders/PLYLoader.js";
import { STLLoader } from "three/examples/jsm/loaders/STLLoader.js";

export class Viewer {
  constructor(container) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf4f6f8);
    this.camera = new THREE.PerspectiveCamera(35, 1, 0.01, 100);
    // z up, as the meshes (and the thumbnails) are: orbit about the vertical axis
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(3.6, -3.0, 1.9);
    const sky = new THREE.HemisphereLight(0xffffff, 0x667788, 1.6);
    sky.position.set(0, 0, 1); // the sky above a z-up scene
    this.scene.add(sky);
    const light = new THREE.DirectionalLight(0xffffff, 1.6);
    light.position.set(2, 4, 3);
    this.camera.add(light);
    this.scene.add(this.camera);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = true;
    this.mesh = null;
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
    this.renderer.setAnimationLoop(() => {
      this.controls.update();
      this.renderer.render(this.scene, this.camera);
    });
  }

  resize() {
    const width = this.container.clientWidth || 300;
    const height = this.container.clientHeight || 240;
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
  }

  clear() {
    if (this.mesh) {
      this.scene.remove(this.mesh);
      this.mesh.traverse((node) => node.geometry && node.geometry.dispose());
      this.mesh = null;
    }
  }

  // buffer: file bytes; format: off, obj, ply, stl or glb
  async show(buffer, format) {
    const object = await parse(buffer, format);
    this.clear();
    fit(object);
    this.mesh = object;
    this.scene.add(object);
    this.controls.reset();
  }
}

const NEUTRAL = new THREE.MeshStandardMaterial({ color: 0x8fa7c2, roughness: 0.65, flatShading: false });

function material(geometry) {
  if (geometry.getAttribute("color")) {
    return new THREE.MeshStandardMaterial({ vertexColors: true, roughness: 0.7 });
  }
  return NEUTRAL;
}

async function parse(buffer, format) {
  if (format === "glb") {
    const gltf = await new GLTFLoader().parseAsync(buffer, "");
    return gltf.scene;
  }
  if (format === "obj") {
    const group = new OBJLoader().parse(new TextDecoder().decode(buffer));
    group.traverse((node) => {
      if (node.isMesh) node.material = NEUTRAL;
    });
    return group;
  }
  let geometry;
  if (format === "stl") geometry = new STLLoader().parse(buffer);
  else if (format === "ply") geometry = new PLYLoader().parse(buffer);
  else if (format === "off") geometry = parseOff(new TextDecoder().decode(buffer));
  else throw new Error(`no viewer for .${format} files`);
  if (!geometry.getAttribute("normal")) geometry.computeVertexNormals();
  return new THREE.Mesh(geometry, material(geometry));
}

// OFF: "OFF", counts, vertices, faces (polygons fanned into triangles)
function parseOff(text) {
  const tokens = text.replace(/#.*$/gm, " ").trim().split(/\s+/);
  let at = 0;
  if (/^C?N?OFF$/i.test(tokens[0])) at = 1;
  const vertexCount = Number(tokens[at]);
  const faceCount = Number(tokens[at + 1]);
  at += 3;
  const positions = new Float32Array(vertexCount * 3);
  for (let i = 0; i < vertexCount * 3; i++) positions[i] = Number(tokens[at + i]);
  at += vertexCount * 3;
  const indices = [];
  for (let f = 0; f < faceCount; f++) {
    const n = Number(tokens[at]);
    const corners = tokens.slice(at + 1, at + 1 + n).map(Number);
    for (let j = 1; j + 1 < n; j++) indices.push(corners[0], corners[j], corners[j + 1]);
    at += 1 + n;
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute("position", new THREE.BufferAttribute(positions, 3));
  geometry.setIndex(indices);
  return geometry;
}

// centre at the origin, longest side 2
function fit(object) {
  const box = new THREE.Box3().setFromObject(object);
  const size = box.getSize(new THREE.Vector3());
  const centre = box.getCenter(new THREE.Vector3());
  const scale = 2 / Math.max(size.x, size.y, size.z, 1e-9);
  object.scale.setScalar(scale);
  object.position.copy(centre.multiplyScalar(-scale));
}
