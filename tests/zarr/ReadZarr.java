import org.leversc.fiji.volume.multires.MultiResolutionSource;
import org.leversc.fiji.volume.zarr.Sources;

/**
 * Opens each path given and prints "path levels X Y Z sum" for time point 0, channel 0 of level 0,
 * through the plugin jar (test_plugin_jar_zarr.py runs it as a single-file program).
 */
public class ReadZarr {
  public static void main(String[] args) throws Exception {
    for (String path : args) {
      try (MultiResolutionSource s = Sources.open(path)) {
        int[] d = s.dims(0);
        float[] out = new float[d[0] * d[1] * d[2]];
        s.read(0, 0, 0, new int[3], d, out);
        double sum = 0;
        for (float v : out) {
          sum += v;
        }
        System.out.println(path + " " + s.levels() + " " + d[0] + " " + d[1] + " " + d[2] + " " + sum);
      }
    }
  }
}
