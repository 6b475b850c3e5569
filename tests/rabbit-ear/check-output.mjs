// Checks what `kamiori fold` writes, from the FOLD file alone, as an outside program would: every frame keeps the
// sheet's edge lengths (isometry) and its faces flat (planarity); the final crease pattern passes Maekawa and
// Kawasaki at every interior vertex whose creases are all folded flat; and every flat frame's `faceOrders` is one
// of the states Rabbit Ear's layer solver (npm rabbit-ear 0.9.32) finds for the sheet folded as that frame has it.
//
// Usage: node check-output.mjs FILE.fold... ; prints one line per file, `RESULT {json}`, and exits 1 when any check
// fails. Nothing here reads kamiori's private keys: faces' flips come from the folded winding, as Rabbit Ear's own.
import fs from "fs";
import ear from "rabbit-ear";

const TOL = 1e-6;

const sub = (a, b) => a.map((x, i) => x - (b[i] ?? 0));
const dot = (a, b) => a.reduce((s, x, i) => s + x * (b[i] ?? 0), 0);
const len = (a) => Math.sqrt(dot(a, a));
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const pad3 = (p) => [p[0], p[1], p[2] ?? 0];

// The size of the sheet (its bounding box's larger side), for tolerances.
const sizeOf = (coords) => {
	const xs = coords.map((p) => p[0]), ys = coords.map((p) => p[1]);
	return Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys)) || 1;
};

// Largest edge-length change between the sheet and a frame, relative to the sheet's size.
const isometryError = (sheet, coords, edges, size) =>
	Math.max(0, ...edges.map(([a, b]) => Math.abs(len(sub(pad3(sheet[a]), pad3(sheet[b]))) - len(sub(coords[a], coords[b]))) / size));

// Largest distance of a face's vertex from the plane of the face (Newell normal through its centre), per size.
const planarityError = (coords, faces, size) => {
	let worst = 0;
	for (const face of faces) {
		const pts = face.map((v) => coords[v]);
		let n = [0, 0, 0];
		pts.forEach((p, i) => { n = n.map((x, k) => x + cross(p, pts[(i + 1) % pts.length])[k]); });
		const nl = len(n);
		if (nl < 1e-15) { continue; }
		n = n.map((x) => x / nl);
		const c = pts.reduce((s, p) => s.map((x, k) => x + p[k] / pts.length), [0, 0, 0]);
		for (const p of pts) { worst = Math.max(worst, Math.abs(dot(sub(p, c), n)) / size); }
	}
	return worst;
};

// Whether every vertex lies in one plane (the frame is flat), and that plane's 2D coordinates.
const flatCoords = (coords, size) => {
	const zs = coords.map((p) => p[2]);
	if (Math.max(...zs) - Math.min(...zs) > TOL * size) { return null; }
	return coords.map((p) => [p[0], p[1]]);
};

// Maekawa and Kawasaki at every interior vertex of the crease pattern whose creases are all M or V (flat folded).
const flatFoldability = (sheet, edges, assignment, size) => {
	const around = sheet.map(() => []);
	edges.forEach(([a, b], e) => { around[a].push([e, b]); around[b].push([e, a]); });
	const bad = [];
	sheet.forEach((p, v) => {
		const incident = around[v];
		if (incident.some(([e]) => assignment[e] === "B" || assignment[e] === "b")) { return; }
		const creases = incident.filter(([e]) => !"FfJjUu".includes(assignment[e]));
		if (creases.length === 0) { return; }
		if (creases.some(([e]) => !"MmVv".includes(assignment[e]))) { return; }
		const m = creases.filter(([e]) => "Mm".includes(assignment[e])).length;
		const maekawa = Math.abs(m - (creases.length - m)) === 2;
		const angles = creases.map(([, w]) => Math.atan2(sheet[w][1] - p[1], sheet[w][0] - p[0])).sort((a, b) => a - b);
		let alternating = 0;
		angles.forEach((a, i) => {
			const next = i + 1 < angles.length ? angles[i + 1] : angles[0] + 2 * Math.PI;
			alternating += (i % 2 === 0 ? 1 : -1) * (next - a);
		});
		const kawasaki = angles.length % 2 === 0 && Math.abs(alternating) < 1e-6;
		if (!maekawa || !kawasaki) { bad.push({ vertex: v, maekawa, kawasaki, at: p.map((x) => +(x / size).toFixed(4)) }); }
	});
	return bad;
};

// Whether a flat frame's faceOrders is one of Rabbit Ear's states of the sheet folded as the frame has it.
const layerCheck = (coords2d, edges, assignment, faces, faceOrders) => {
	const graph = {
		vertices_coords: coords2d,
		edges_vertices: edges,
		edges_assignment: assignment.map((a) => ("Jj".includes(a) ? "F" : a)),
		faces_vertices: faces,
	};
	ear.graph.populate(graph);
	const ccw = ear.graph.makeFacesWinding(graph);
	const solver = ear.layer.solver(graph);
	if (!solver) { return { member: false, error: "Rabbit Ear finds no state" }; }
	const ours = {};
	for (const [f, g, s] of faceOrders) {
		// FOLD: s = +1 when f lies on the side g's normal points to; Rabbit Ear: +1 when f is above g along +z.
		const above = s * (ccw[g] ? 1 : -1);
		if (f < g) { ours[`${f} ${g}`] = above; } else { ours[`${g} ${f}`] = -above; }
	}
	const agrees = (solution) => Object.keys(solution).every((key) => ours[key] === solution[key]);
	let member = agrees(solver.root);
	for (const options of solver.branches) { member = member && options.some(agrees); }
	const theirs = new Set(Object.keys(solver.solution()));
	const missing = [...theirs].filter((k) => !(k in ours)).length;
	return { member, states: solver.count().reduce((a, b) => a * b, 1), missing, error: null };
};

const checkFile = (file) => {
	const fold = JSON.parse(fs.readFileSync(file, "utf8"));
	const sheet = fold.vertices_coords;
	const edges = fold.edges_vertices;
	const faces = fold.faces_vertices;
	const size = sizeOf(sheet);
	const frames = fold.file_frames ?? [];
	const problems = [];
	let flatFrames = 0;
	frames.forEach((frame, i) => {
		const title = frame.frame_title ?? `frame ${i + 1}`;
		const coords = (frame.vertices_coords ?? sheet).map(pad3);
		const assignment = frame.edges_assignment ?? fold.edges_assignment;
		const iso = isometryError(sheet, coords, edges, size);
		if (iso > TOL) { problems.push(`${title}: an edge's length changes by ${iso.toExponential(2)} of the sheet`); }
		const planar = planarityError(coords, faces, size);
		if (planar > TOL) { problems.push(`${title}: a face is bent by ${planar.toExponential(2)} of the sheet`); }
		const flat = flatCoords(coords, size);
		if (!flat || !frame.faceOrders) { return; }
		flatFrames += 1;
		const layers = layerCheck(flat, edges, assignment, faces, frame.faceOrders);
		if (layers.error) { problems.push(`${title}: ${layers.error}`); }
		else if (!layers.member) { problems.push(`${title}: faceOrders is not one of Rabbit Ear's ${layers.states} states`); }
		else if (layers.missing > 0) { problems.push(`${title}: faceOrders leaves out ${layers.missing} pairs Rabbit Ear orders`); }
	});
	const last = frames[frames.length - 1];
	const finalAssignment = last?.edges_assignment ?? fold.edges_assignment;
	const lastFlat = last ? flatCoords((last.vertices_coords ?? sheet).map(pad3), size) : null;
	if (lastFlat) {
		for (const b of flatFoldability(sheet, edges, finalAssignment, size)) {
			problems.push(`final crease pattern: vertex ${b.vertex} at ${b.at} fails ${b.maekawa ? "" : "Maekawa "}${b.kawasaki ? "" : "Kawasaki"}`.trim());
		}
	}
	return { file, frames: frames.length, flatFrames, problems };
};

let failed = false;
for (const file of process.argv.slice(2)) {
	let result;
	try { result = checkFile(file); } catch (e) { result = { file, problems: [`unreadable: ${e.message}`] }; }
	failed = failed || result.problems.length > 0;
	console.log(`RESULT ${JSON.stringify(result)}`);
}
process.exit(failed ? 1 : 0);
