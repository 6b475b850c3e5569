// Validates .glb files with Khronos's glTF validator (npm gltf-validator 2.0.0-dev.3.10, the reference checker of
// the glTF 2.0 specification that viewers are built against): for each file given, prints one line
// `RESULT {"file", "errors", "warnings", "messages", "animations", "morphTargets", "materials", "vertices"}` (messages: the first few errors
// and warnings, code and pointer) and exits 1 when any file has an error.
import fs from "fs";
import validator from "gltf-validator";

let failed = false;
for (const file of process.argv.slice(2)) {
	let result;
	try {
		const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), { maxIssues: 100 });
		const issues = report.issues;
		const messages = issues.messages
			.filter((m) => m.severity <= 1)
			.slice(0, 8)
			.map((m) => `${m.severity === 0 ? "error" : "warning"} ${m.code} ${m.pointer ?? ""}: ${m.message}`);
		const info = report.info ?? {};
		result = {
			file,
			errors: issues.numErrors,
			warnings: issues.numWarnings,
			messages,
			animations: info.animationCount ?? 0,
			morphTargets: info.hasMorphTargets ?? false,
			materials: info.materialCount ?? 0,
			vertices: info.totalVertexCount ?? 0,
		};
	} catch (e) {
		result = { file, errors: 1, warnings: 0, messages: [`unreadable: ${e.message ?? e}`] };
	}
	failed = failed || result.errors > 0;
	console.log(`RESULT ${JSON.stringify(result)}`);
}
process.exit(failed ? 1 : 0);
