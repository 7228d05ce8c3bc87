import org.leversc.fiji.params.ViewParams;
import org.leversc.fiji.ui.Navigation;

/**
 * Replays a drag as the viewer's window applies it (ui.Navigation.rotate, one call per pointer
 * move, each on the view the previous one left), so the browser test can compare the page's
 * worldRot with the window's. Arguments: the 16 numbers of the worldRot before the drag, then
 * x0 y0 x1 y1 w h per move (pixels of the render area); prints the 16 numbers after it.
 *
 * <p>Run as a single-file program: java -cp target/classes tests/browser/WindowDrag.java …
 */
public class WindowDrag {
  public static void main(String[] args) {
    double[] rot = new double[16];
    for (int i = 0; i < 16; i++) {
      rot[i] = Double.parseDouble(args[i]);
    }
    ViewParams v = ViewParams.defaults(new double[] {0, 0, 0}).withWorldRot(rot);
    for (int i = 16; i + 6 <= args.length; i += 6) {
      double[] m = new double[6];
      for (int k = 0; k < 6; k++) {
        m[k] = Double.parseDouble(args[i + k]);
      }
      v = Navigation.rotate(v, m[0], m[1], m[2], m[3], (int) m[4], (int) m[5]);
    }
    StringBuilder out = new StringBuilder();
    for (double d : v.worldRot()) {
      out.append(Double.toString(d)).append(' ');
    }
    System.out.println(out.toString().trim());
  }
}
