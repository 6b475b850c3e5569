// Checks layer orders written by kamiori-core's flat solver (core/tests/flat_rabbit_ear.rs) with Rabbit Ear's
// layer solver (npm rabbit-ear 0.9.32, an independent implementation): for each FOLD file given, Rabbit Ear solves
// the folded graph (2D folded vertices_coords, edges, assignments, faces), and we compare its number of states
// with ours ("kamiori:states") and check that our faceOrders are one of its states.
//
// Our faceOrders are FOLD's [f, g, s] (s = +1: f lies on the side g's normal points to); Rabbit Ear's solutions
// give world stacking (+1: f above g along +z), so above(f, g) = s * up(g), up(g) = -1 for a face whose back is
// up ("kamiori:faces_flipped", which must agree with Rabbit Ear's own winding of the folded face).
//
// A file with "kamiori:expect_member": false holds an order that must not be a state (a control).
// Prints one line per file: RESULT {"file", "ours", "theirs", "member", "expect", "error"}; exits 1 on any
// disagreement.
import fs from "fs";
import ear from "rabbit-ear";

const product = (counts) => counts.reduce((a, b) => a * b, 1);

const checkFile = (file) => {
	const fold = JSON.parse(fs.readFileSync(file, "utf8"));
	const graph = {
		vertices_coords: fold.vertices_coords,
		edges_vertices: fold.edges_vertices,
		edges_assignment: fold.edges_assignment,
		faces_vertices: fold.faces_vertices,
	};
	ear.graph.populate(graph);
	const flipped = fold["kamiori:faces_flipped"];
	// Rabbit Ear's own idea of which faces are flipped: the folded polygon's winding.
	const winding = ear.graph.makeFacesWinding(graph);
	const windingAgrees = winding.every((ccw, f) => ccw === !flipped[f]);
	const solver = ear.layer.solver(graph);
	if (!solver) {
		return { file, ours: fold["kamiori:states"], theirs: 0, member: false, error: "Rabbit Ear finds no state" };
	}
	const theirs = product(solver.count());
	// Our order in Rabbit Ear's terms, keyed "f g" with f < g.
	const ours = {};
	for (const [f, g, s] of fold.faceOrders) {
		const above = s * (flipped[g] ? -1 : 1);
		if (f < g) { ours[`${f} ${g}`] = above; } else { ours[`${g} ${f}`] = -above; }
	}
	const agrees = (solution) => Object.keys(solution).every(key => ours[key] === solution[key]);
	// Ours is a state iff the root agrees and, per branch, some option agrees.
	let member = agrees(solver.root);
	for (const options of solver.branches) {
		member = member && options.some(agrees);
	}
	// Every pair Rabbit Ear orders is one of ours and no more.
	const theirKeys = new Set(Object.keys(solver.solution()));
	const samePairs = theirKeys.size === Object.keys(ours).length
		&& Object.keys(ours).every(key => theirKeys.has(key));
	let error = null;
	if (!samePairs) { error = `pairs differ: ours ${Object.keys(ours).length}, theirs ${theirKeys.size}`; }
	if (!windingAgrees) { error = "faces_flipped disagrees with the folded winding"; }
	const expect = fold["kamiori:expect_member"] !== false;
	return { file, ours: fold["kamiori:states"], theirs, member, expect, error };
};

let failed = false;
for (const file of process.argv.slice(2)) {
	let result;
	try {
		result = checkFile(file);
	} catch (e) {
		result = { file, error: String(e) };
	}
	if (result.error || result.member !== result.expect || result.ours !== result.theirs) { failed = true; }
	process.stdout.write(`RESULT ${JSON.stringify(result)}\n`);
}
process.exit(failed ? 1 : 0);
