// The LEVERSC paper's movie on an image (the built-in sample when run with
// scripts/run-script), in Groovy with the viewer's SciJava service: zoom in, turn 180° about
// y, sweep a behind-plane clip from the back to just behind the centre, turn back, sweep the
// slice towards the camera. Writes an uncompressed AVI with ImageJ's writer.
#@ LeverscService lsc
#@ ImagePlus imp
#@ File output
#@ int fps
#@ int width
#@ int height

import ij.ImagePlus
import ij.ImageStack
import ij.plugin.filter.AVI_Writer

def figure = lsc.show(imp)
figure.setUiParams([sidebar: "none", webToolbar: "none", clockButton: "none", planeGrid: "none"])
def (cx, cy, cz) = [(imp.width - 1) / 2, (imp.height - 1) / 2, (imp.NSlices - 1) / 2]
def frames = new ImageStack(width, height)
def capture = { frames.addSlice(figure.capture(width, height).getProcessor()) }
def turn = { double degrees, int steps ->
  steps.times {
    figure.rotate(0, 1, 0, degrees / steps)  // about the screen's y axis, from the current view
    capture()
  }
}

figure.setViewParams([zoom: 0, clipMode: 0])
fps.times { i ->
  figure.setViewParams([zoom: 0.4 * i / (fps - 1)])
  capture()
}
turn(180, 2 * fps)
figure.setViewParams([clipMode: 1])
fps.times { i ->  // turned about y, the first slices are at the back
  figure.setViewParams([planeCenter: [cx, cy, (cz - 2) * i / (fps - 1)]])
  capture()
}
turn(-180, 2 * fps)
figure.setViewParams([clipMode: 2])
(2 * fps).times { i ->  // from the last slice towards the camera
  figure.setViewParams([planeCenter: [cx, cy, (imp.NSlices - 1) * (1 - i / (2 * fps - 1))]])
  capture()
}
new AVI_Writer().writeImage(new ImagePlus("movie", frames), output.path,
    AVI_Writer.NO_COMPRESSION, 100)
println "wrote ${output}: ${frames.size} frames of ${width}x${height}"
