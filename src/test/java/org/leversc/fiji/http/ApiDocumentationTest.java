package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.lang.reflect.RecordComponent;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.params.ChannelParams;
import org.leversc.fiji.params.UiParams;
import org.leversc.fiji.params.ViewParams;

/**
 * docs/API.md against the server: every route the server registers, every parameter field it reads
 * and writes, every {@code /loadfig} header field, every query parameter and every field of the
 * {@code /info} and {@code /pick} answers must be documented there, and every documented route and
 * parameter field must exist. The fields of each table are the backticked names in the first column
 * of the table that follows a marker line {@code <!-- fields: NAME -->}; routes are the {@code
 * METHOD /path} names in headings.
 */
class ApiDocumentationTest {

  static final Path API = Path.of("docs", "API.md");
  static final Path HTTP_SOURCES = Path.of("src", "main", "java", "org", "leversc", "fiji", "http");

  private static ServerFixture f;
  private static String doc;

  @BeforeAll
  static void start() throws IOException {
    f = new ServerFixture();
    assertEquals(200, f.postFixture("two").status());
    doc = Files.readString(API);
  }

  @AfterAll
  static void stop() {
    f.close();
  }

  @Test
  void everyRouteIsDocumentedAndEveryDocumentedRouteExists() {
    Set<String> served = new TreeSet<>(f.server.registeredRoutes());
    Set<String> documented = new TreeSet<>();
    Matcher m = Pattern.compile("(?m)^#{2,4} .*$").matcher(doc);
    Pattern route = Pattern.compile("\\b(GET|POST|PUT|PATCH|DELETE|WS) (/[^\\s`,;)]*)");
    while (m.find()) {
      Matcher r = route.matcher(m.group());
      while (r.find()) {
        documented.add(r.group(1) + " " + r.group(2));
      }
    }
    compare(
        "route",
        served,
        documented,
        "a heading (e.g. \"### %s\") with what it does, its parameters, its answer and errors",
        "the server registers no such route (FigureServer)",
        true);
  }

  @Test
  void everyViewParamsFieldIsDocumented() throws IOException {
    Set<String> fields = keys(json("/viewParams"));
    for (RecordComponent c : ViewParams.class.getRecordComponents()) {
      fields.add(c.getName());
    }
    compare("viewParams", fields, table("viewParams"), rowHint("viewParams"), "not a field", true);
  }

  @Test
  void everyRenderParamsFieldIsDocumented() throws IOException {
    JsonNode channels = json("/renderParams");
    assertTrue(channels.isArray() && channels.size() == 2, channels.toString());
    Set<String> fields = keys(channels.get(0));
    for (RecordComponent c : ChannelParams.class.getRecordComponents()) {
      fields.add(c.getName()); // color is also accepted on the wire (alias of color_)
    }
    compare(
        "renderParams",
        fields,
        table("renderParams"),
        rowHint("renderParams"),
        "not a field",
        true);
  }

  @Test
  void everyUiParamsFieldIsDocumented() throws IOException {
    Set<String> fields = keys(json("/uiParams"));
    fields.addAll(UiParams.FIELDS);
    compare("uiParams", fields, table("uiParams"), rowHint("uiParams"), "not a field", true);
  }

  /** The header fields are the capitalised names the decoder asks its header for. */
  @Test
  void everyLoadfigHeaderFieldIsDocumented() throws IOException {
    Set<String> fields = new TreeSet<>();
    for (Path java : httpSources()) {
      Matcher m =
          Pattern.compile("\\.get\\(\"([A-Z][A-Za-z]*)\"\\)").matcher(Files.readString(java));
      while (m.find()) {
        fields.add(m.group(1));
      }
    }
    assertTrue(fields.contains("Dimensions"), "no header field found in " + HTTP_SOURCES);
    compare(
        "/loadfig header field",
        fields,
        table("loadfig-header"),
        rowHint("loadfig-header"),
        "no source in the http package reads it",
        true);
  }

  @Test
  void everyQueryParameterIsDocumented() throws IOException {
    Set<String> params = new TreeSet<>();
    for (Path java : httpSources()) {
      Matcher m =
          Pattern.compile("queryParam\\(\"([A-Za-z_]+)\"\\)").matcher(Files.readString(java));
      while (m.find()) {
        params.add(m.group(1));
      }
    }
    compare("query parameter", params, table("query"), rowHint("query"), "no route reads it", true);
  }

  @Test
  void everyInfoFieldIsDocumented() throws IOException {
    JsonNode info = json("/info");
    compare("/info field", keys(info), table("info"), rowHint("info"), "", false);
    compare(
        "/info image field",
        keys(info.get("image")),
        table("info-image"),
        rowHint("info-image"),
        "",
        false);
  }

  @Test
  void everyPickFieldIsDocumented() throws IOException {
    JsonNode pick = json("/pick?x=32&y=24");
    compare("/pick field", keys(pick), table("pick"), rowHint("pick"), "", false);
  }

  private static JsonNode json(String path) throws IOException {
    RawHttp.Response r = RawHttp.get(f.port, path);
    assertEquals(200, r.status(), path + ": " + r.text());
    return ServerFixture.json(r);
  }

  private static Set<String> keys(JsonNode o) {
    Set<String> out = new TreeSet<>();
    for (Iterator<String> it = o.fieldNames(); it.hasNext(); ) {
      out.add(it.next());
    }
    return out;
  }

  private static List<Path> httpSources() throws IOException {
    try (Stream<Path> s = Files.list(HTTP_SOURCES)) {
      return s.filter(p -> p.toString().endsWith(".java")).sorted().toList();
    }
  }

  private static String rowHint(String table) {
    return "a row \"| `%s` | … |\" to the table after \"<!-- fields: " + table + " -->\"";
  }

  /** The backticked names of the first column of the table after {@code <!-- fields: name -->}. */
  static Set<String> table(String name) {
    return tables(doc).getOrDefault(name, Set.of());
  }

  static Map<String, Set<String>> tables(String markdown) {
    Map<String, Set<String>> out = new LinkedHashMap<>();
    String current = null;
    boolean inTable = false;
    Pattern marker = Pattern.compile("<!--\\s*fields:\\s*([\\w-]+)\\s*-->");
    Pattern name = Pattern.compile("`([^`]+)`");
    for (String line : markdown.split("\n")) {
      Matcher mk = marker.matcher(line);
      if (mk.find()) {
        current = mk.group(1);
        out.putIfAbsent(current, new TreeSet<>());
        inTable = false;
        continue;
      }
      if (current == null) {
        continue;
      }
      String t = line.trim();
      if (t.startsWith("|")) {
        inTable = true;
        String first = t.substring(1).split("\\|", -1)[0];
        Matcher n = name.matcher(first);
        while (n.find()) {
          out.get(current).add(n.group(1));
        }
      } else if (inTable || !t.isEmpty()) {
        current = null; // the table (or whatever followed the marker) ended
        inTable = false;
      }
    }
    return out;
  }

  /**
   * Fails naming each field the server has and the document lacks (and, where {@code twoWays}, each
   * documented one the server lacks), with what to add where.
   */
  private static void compare(
      String what,
      Set<String> actual,
      Set<String> documented,
      String addHint,
      String staleHint,
      boolean twoWays) {
    List<String> problems = new ArrayList<>();
    for (String a : actual) {
      if (!documented.contains(a)) {
        problems.add(
            what + " \"" + a + "\" is not documented in docs/API.md: add " + addHint.formatted(a));
      }
    }
    if (twoWays) {
      for (String d : documented) {
        if (!actual.contains(d)) {
          problems.add(
              what
                  + " \""
                  + d
                  + "\" is documented in docs/API.md but "
                  + staleHint
                  + ": remove it or fix its name");
        }
      }
    }
    if (!problems.isEmpty()) {
      fail(String.join("\n", problems));
    }
  }

  @Test
  void theTableReaderTakesTheFirstColumnOfTheMarkedTableOnly() {
    String md =
        String.join(
            "\n",
            "<!-- fields: a -->",
            "",
            "| field | meaning |",
            "| --- | --- |",
            "| `x`, `y` | uses `z` |",
            "",
            "| `w` | not in a marked table |",
            "<!-- fields: b -->",
            "| `v` | |");
    assertEquals(Map.of("a", Set.of("x", "y"), "b", Set.of("v")), tables(md));
  }
}
