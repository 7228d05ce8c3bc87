package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.params.UiElement;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.volume.SampleSpheroid;

/**
 * Unknown parameter fields (SPEC §5) are accepted, as LEVERSC clients send back what they read, and
 * named in the answer's {@code X-Leversc-Ignored} header and in the figure's log.
 */
class IgnoredFieldsTest {

  private final List<String> log = new CopyOnWriteArrayList<>();
  private Figure figure;
  private FigureServer server;

  @BeforeEach
  void start() {
    figure = new Figure(7, "test figure", new CpuRenderer(2), 64, 48, log::add);
    figure.show(new SampleSpheroid(16, 16, 8));
    server = FigureServer.start(figure, 0, ServerOptions.fromEnvironment().withToken(null));
  }

  @AfterEach
  void stop() {
    server.close();
    figure.close();
  }

  private String ignored(RawHttp.Response r) {
    assertEquals(200, r.status(), r.text());
    return r.headers().get(FigureServer.IGNORED_HEADER.toLowerCase(java.util.Locale.ROOT));
  }

  @Test
  void aTypoInViewParamsIsAcceptedAndNamed() throws Exception {
    double zoom = figure.state().view().zoom();
    RawHttp.Response r = RawHttp.postJson(server.port(), "/viewParams", "{\"zom\": 0.5}");
    assertEquals("viewParams.zom", ignored(r));
    assertEquals(zoom, figure.state().view().zoom(), "nothing else changed");
    assertTrue(log.stream().anyMatch(m -> m.contains("viewParams.zom")), log.toString());
  }

  @Test
  void knownFieldsApplyBesideTheIgnoredOnes() throws Exception {
    RawHttp.Response r =
        RawHttp.postJson(
            server.port(), "/viewParams", "{\"zoom\": 0.25, \"zom\": 1, \"extra\": {\"a\": 1}}");
    assertEquals("viewParams.zom, viewParams.extra", ignored(r));
    assertEquals(0.25, figure.state().view().zoom());
  }

  @Test
  void everyChannelsUnknownFieldsAreNamedWithTheirIndex() throws Exception {
    RawHttp.Response r =
        RawHttp.postJson(
            server.port(),
            "/renderParams",
            "[{\"alpha\": 0.5, \"colour\": [1, 0, 0]}, {\"color\": [0, 1, 0], \"brite\": 0.9}]");
    assertEquals("renderParams[0].colour, renderParams[1].brite", ignored(r));
    assertEquals(0.5, figure.state().render().get(0).alpha());
    assertEquals(1.0, figure.state().render().get(1).color()[1], "color is an alias, not ignored");
    // A single object means channel 1.
    assertEquals(
        "renderParams[0].alhpa",
        ignored(RawHttp.postJson(server.port(), "/renderParams", "{\"alhpa\": 0.1}")));
  }

  @Test
  void uiParamsNamesWhatItDoesNotShow() throws Exception {
    RawHttp.Response r =
        RawHttp.postJson(server.port(), "/uiParams", "{\"sidebar\": \"none\", \"sidbar\": \"\"}");
    assertEquals("uiParams.sidbar", ignored(r));
    assertFalse(figure.state().ui().isShown(UiElement.SIDEBAR));
  }

  @Test
  void whatAClientReadIsSentBackWithoutAnyIgnored() throws Exception {
    for (String kind : List.of("viewParams", "renderParams", "uiParams")) {
      String read = RawHttp.get(server.port(), "/" + kind).text();
      assertNull(ignored(RawHttp.postJson(server.port(), "/" + kind, read)), kind);
    }
    assertTrue(log.stream().noneMatch(m -> m.contains("ignored")), log.toString());
  }

  @Test
  void aRefusedUpdateNamesNoIgnoredFields() throws Exception {
    RawHttp.Response r =
        RawHttp.postJson(server.port(), "/viewParams", "{\"zoom\": \"far\", \"zom\": 1}");
    assertEquals(400, r.status());
    assertNull(r.headers().get("x-leversc-ignored"));
  }
}
