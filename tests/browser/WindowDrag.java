import org.leversc.fiji.math.VolumeGeometry;
import org.leversc.fiji.params.ViewParams;
import org.leversc.fiji.ui.Navigation;

/**
 * Replays gestures as the viewer's window applies them (ui.Navigation, one call per pointer move
 * or wheel event, each on the view the previous one left), so the browser tests can compare the
 * page's result with the window's. Prints the result as numbers separated by spaces.
 *
 * <ul>
 *   <li>{@code rotate R1 … R16 (x0 y0 x1 y1 w h)…}: worldRot after the moves
 *   <li>{@code pan X Y Z sx sy sz zoom panX panY (dx dy w h)…}: pan after the moves
 *   <li>{@code zoom zoom clicks…}: zoom after the wheel events
 * </ul>
 *
 * <p>Run as a single-file program (java -cp target/classes tests/browser/WindowDrag.java …) or
 * compiled once, as the browser tests do.
 */
public class WindowDrag {
  public static void main(String[] args) {
    double[] a = new double[args.length - 1];
    for (int i = 1; i < args.length; i++) {
      a[i - 1] = Double.parseDouble(args[i]);
    }
    ViewParams v = ViewParams.defaults(new double[] {0, 0, 0});
    double[] out;
    switch (args[0]) {
      case "rotate" -> {
        v = v.withWorldRot(java.util.Arrays.copyOf(a, 16));
        for (int i = 16; i + 6 <= a.length; i += 6) {
          v = Navigation.rotate(v, a[i], a[i + 1], a[i + 2], a[i + 3], (int) a[i + 4], (int) a[i + 5]);
        }
        out = v.worldRot();
      }
      case "pan" -> {
        VolumeGeometry g =
            new VolumeGeometry(
                new int[] {(int) a[0], (int) a[1], (int) a[2]}, new double[] {a[3], a[4], a[5]});
        v = v.withZoom(a[6]).withPan(a[7], a[8]);
        for (int i = 9; i + 4 <= a.length; i += 4) {
          v = Navigation.pan(v, g, a[i], a[i + 1], (int) a[i + 2], (int) a[i + 3]);
        }
        out = v.pan();
      }
      case "zoom" -> {
        v = v.withZoom(a[0]);
        for (int i = 1; i < a.length; i++) {
          v = Navigation.zoom(v, a[i]);
        }
        out = new double[] {v.zoom()};
      }
      default -> throw new IllegalArgumentException("rotate, pan or zoom, not " + args[0]);
    }
    StringBuilder s = new StringBuilder();
    for (double d : out) {
      s.append(Double.toString(d)).append(' ');
    }
    System.out.println(s.toString().trim());
  }
}
