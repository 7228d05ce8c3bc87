package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertEquals;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.params.ParamsJson;
import org.leversc.fiji.render.CpuRenderer;

/** A figure with the CPU renderer served on a free port. */
final class ServerFixture implements AutoCloseable {

  /** The requests the original client sent, captured byte for byte (see its README). */
  static final Path LBIN = Path.of("src", "test", "resources", "lbin");

  final Figure figure;
  final FigureServer server;
  final int port;

  ServerFixture() {
    this(ServerOptions.fromEnvironment().withToken(null));
  }

  ServerFixture(ServerOptions options) {
    figure = new Figure(7, "test figure", new CpuRenderer(2), 64, 48, msg -> {});
    server = FigureServer.start(figure, 0, options);
    port = server.port();
  }

  static JsonNode json(RawHttp.Response r) throws IOException {
    return ParamsJson.parse(r.body());
  }

  /** The shown image's [x, y, z] as {@code /info} gives it, e.g. {@code [6,5,4]}. */
  static String dimensions(int port) throws IOException {
    RawHttp.Response r = RawHttp.get(port, "/info");
    assertEquals(200, r.status(), r.text());
    return json(r).get("image").get("Dimensions").toString();
  }

  /** The captured request of a fixture folder, with its own Content-Type. */
  RawHttp.Response postFixture(String folder) throws IOException {
    Path dir = LBIN.resolve(folder);
    JsonNode headers = ParamsJson.parse(dir.resolve("loadfig.headers.json"));
    return RawHttp.post(
        port,
        "/loadfig",
        headers.get("Content-Type").asText(),
        Files.readAllBytes(dir.resolve("loadfig.body")));
  }

  /** Random channels for an upload. */
  static List<byte[]> randomChannels(int n, int voxels, long seed) {
    Random r = new Random(seed);
    List<byte[]> out = new ArrayList<>();
    for (int c = 0; c < n; c++) {
      byte[] b = new byte[voxels];
      r.nextBytes(b);
      out.add(b);
    }
    return out;
  }

  @Override
  public void close() {
    server.close();
    figure.close();
  }
}
