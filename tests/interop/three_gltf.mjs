// three.js (the viewer's, web/node_modules) loads a .glb motiongen wrote: its
// GLTFLoader builds the skeleton's bones and the animation clip, an
// AnimationMixer poses it at every frame time, and the bones' world positions
// are compared with motiongen's joint positions (POSITIONS.json: frames x
// joints x 3, the joints in NAMES order).
// usage: node three_gltf.mjs WEB_DIR IN.glb POSITIONS.json FPS
import { readFileSync } from 'node:fs';
import { pathToFileURL } from 'node:url';

const [web, glb, positionsFile, fpsText] = process.argv.slice(2);
const THREE = await import(pathToFileURL(`${web}/node_modules/three/build/three.module.js`));
const { GLTFLoader } = await import(pathToFileURL(`${web}/node_modules/three/examples/jsm/loaders/GLTFLoader.js`));
const want = JSON.parse(readFileSync(positionsFile, 'utf8'));
const fps = Number(fpsText);
const bytes = readFileSync(glb);
const gltf = await new Promise((resolve, reject) =>
  new GLTFLoader().parse(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.length), '', resolve, reject));
const bones = [];
gltf.scene.traverse((o) => { if (o.isBone) bones.push(o); });
const clip = gltf.animations[0];
const mixer = new THREE.AnimationMixer(gltf.scene);
const action = mixer.clipAction(clip);
action.setLoop(THREE.LoopOnce, 1);
action.clampWhenFinished = true;  // the last frame time is the clip's end: hold it, do not wrap to the start
action.play();
let worst = 0;
const p = new THREE.Vector3();
for (let f = 0; f < want.positions.length; f++) {
  mixer.setTime(f / fps);
  gltf.scene.updateMatrixWorld(true);
  want.names.forEach((name, j) => {
    const bone = gltf.scene.getObjectByName(name);
    bone.getWorldPosition(p);
    const [x, y, z] = want.positions[f][j];
    worst = Math.max(worst, Math.hypot(p.x - x, p.y - y, p.z - z));
  });
}
const frames = Math.round(clip.duration * fps) + 1;
const checks = [
  [bones.length === want.names.length, `three.js built ${bones.length} bones for ${want.names.length} joints`],
  [frames === want.positions.length, `its animation spans ${frames} frames of ${want.positions.length}`],
  [worst < 1e-4, `bone world positions agree with motiongen's within ${worst.toExponential(2)} units (limit 1e-4)`],
];
for (const [ok, what] of checks) console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
process.exit(checks.every(([ok]) => ok) ? 0 : 1);
