// Parses a BVH with three.js's BVHLoader and prints, as JSON, every joint's world position
// at every frame after three.js's own forward kinematics (Object3D matrices). The tests
// compare these with reactgan's FK. Usage: node bvh_positions.mjs FILE.bvh
import fs from 'fs';
import { Vector3 } from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';

const text = fs.readFileSync(process.argv[2], 'utf8');
const { skeleton, clip } = new BVHLoader().parse(text);
const bones = skeleton.bones.filter((bone) => bone.name !== 'ENDSITE');
const byName = new Map(bones.map((bone) => [bone.name, bone]));
const frames = clip.tracks[0].times.length;
const out = { joints: bones.map((bone) => bone.name), frame_time: clip.tracks[0].times[1] ?? 0, positions: [] };
for (let f = 0; f < frames; ++f) {
  // Each track's keyframe f is frame f: set it directly (no interpolation involved).
  for (const track of clip.tracks) {
    const [name, property] = track.name.split('.');
    const bone = byName.get(name);
    const size = track.getValueSize();
    const values = track.values.slice(f * size, (f + 1) * size);
    if (property === 'position') bone.position.fromArray(values);
    else bone.quaternion.fromArray(values);
  }
  skeleton.bones[0].updateMatrixWorld(true);
  out.positions.push(bones.map((bone) => bone.getWorldPosition(new Vector3()).toArray()));
}
console.log(JSON.stringify(out));
