// Groovy with the viewer's service on an imglib2 image: show it, set parameters, capture a
// frame as an ImagePlus and save it. Run: bash scripts/run-script --no-sample
//   scripts/imglib2_example.groovy output=frame.png
#@ LeverscService lsc
#@ File output

import ij.IJ
import net.imglib2.img.array.ArrayImgs

// Two channels of 64×64×32 (axes X, Y, Z, C): a ball and a ramp.
def img = ArrayImgs.floats(64, 64, 32, 2)
def c = img.localizingCursor()
while (c.hasNext()) {
  c.fwd()
  def (x, y, z, ch) = [c.getIntPosition(0), c.getIntPosition(1), c.getIntPosition(2), c.getIntPosition(3)]
  def r = Math.sqrt((x - 32) ** 2 + (y - 32) ** 2 + (2 * z - 32) ** 2)
  c.get().set((float) (ch == 0 ? Math.max(0, 20 - r) : x / 63))
}
def figure = lsc.show(img, "XYZC", [0.5, 0.5, 1.0] as double[], "imglib2 example")
figure.setRenderParams([[color_: [1, 0.5, 0]], [alpha: 0.05, dark: 0.5, color_: [0, 0.6, 1]]])
figure.setUiParams([planeGrid: "none"])
figure.setViewParams([zoom: 0.3, worldRot: org.leversc.fiji.math.Mat3.rotation(1, 1, 0, 0.6)
    .toColumnMajor4x4() as List])
println "view: ${figure.viewParams.zoom}, channels: ${figure.renderParams.size()}"
def frame = figure.capture(200, 150)
IJ.saveAs(frame, "PNG", output.path)
println "wrote ${output}"
