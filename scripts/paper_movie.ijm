// The LEVERSC paper's movie on the current image (the built-in sample when run with
// scripts/run-script), as a Fiji macro: zoom in, turn 180° about y, sweep a behind-plane
// clip from the back to just behind the centre, turn back, sweep the slice towards the camera.
// Arguments: "out=movie.avi fps=10 width=640 height=480" (all optional).
args = getArgument();
out = argument(args, "out", "movie.avi");
fps = parseInt(argument(args, "fps", "10"));
width = parseInt(argument(args, "width", "640"));
height = parseInt(argument(args, "height", "480"));

setBatchMode(true);
getDimensions(nx, ny, nc, nz, nt);
run("Leversc Viewer");  // shows the current image and makes Ext.leverscXxx available
Ext.leverscSet("uiParams", "{\"sidebar\": \"none\", \"webToolbar\": \"none\", \"clockButton\": \"none\", \"planeGrid\": \"none\"}");
cx = (nx - 1) / 2; cy = (ny - 1) / 2; cz = (nz - 1) / 2;
Ext.leverscSet("viewParams", "{\"zoom\": 0, \"clipMode\": 0}");

for (i = 0; i < fps; i++) {  // 1 s of zoom
  Ext.leverscSetValue("viewParams", "zoom", "" + 0.4 * i / (fps - 1));
  Ext.leverscAddFrame("movie", width, height);
}
for (i = 0; i < 2 * fps; i++) {
  Ext.leverscRotate(0, 1, 0, 180 / (2 * fps));
  Ext.leverscAddFrame("movie", width, height);
}
Ext.leverscSetValue("viewParams", "clipMode", "1");
for (i = 0; i < fps; i++) {  // turned about y, the first slices are at the back
  z = (cz - 2) * i / (fps - 1);
  Ext.leverscSetValue("viewParams", "planeCenter", "[" + cx + ", " + cy + ", " + z + "]");
  Ext.leverscAddFrame("movie", width, height);
}
for (i = 0; i < 2 * fps; i++) {
  Ext.leverscRotate(0, 1, 0, -180 / (2 * fps));
  Ext.leverscAddFrame("movie", width, height);
}
Ext.leverscSetValue("viewParams", "clipMode", "2");
for (i = 0; i < 2 * fps; i++) {  // from the last slice towards the camera
  z = (nz - 1) * (1 - i / (2 * fps - 1));
  Ext.leverscSetValue("viewParams", "planeCenter", "[" + cx + ", " + cy + ", " + z + "]");
  Ext.leverscAddFrame("movie", width, height);
}
selectImage("movie");
run("AVI... ", "compression=None frame=" + fps + " save=[" + out + "]");
print("wrote " + out + ": " + nSlices + " frames of " + width + "x" + height);

function argument(args, key, fallback) {
  parts = split(args, " ");
  for (i = 0; i < parts.length; i++) {
    if (startsWith(parts[i], key + "=")) return substring(parts[i], lengthOf(key) + 1);
  }
  return fallback;
}
