package org.leversc.fiji;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * The packages of src/main depend on each other in one direction: no cycle between packages, and
 * the layering rules below. A package depends on another where one of its files names a type of it:
 * an import (also static or on demand) or a qualified name in code or javadoc (which the file-level
 * view of an IDE hides). Subpackages are packages of their own.
 */
class PackageDependenciesTest {

  static final Path MAIN = Path.of("src", "main", "java");
  static final String ROOT = "org.leversc.fiji";

  /** Dependencies that must not exist, as "from -> to" with why. */
  static final Map<String, String> FORBIDDEN =
      Map.of(
          "params -> volume.multires",
          "the figure's state holds values; the image that owns loaders and caches is the"
              + " figure's",
          "http -> render.gl",
          "the server works without GL (headless figures use the CPU renderer)",
          "render -> render.gl",
          "render is what both renderers share; GL builds on it");

  /**
   * Forbidden dependencies that the code still has while the work that removes them is under way.
   * Each entry must still be true: once the code is clean, the entry has to go (and the rule then
   * holds for good).
   */
  static final Set<String> NOT_YET = Set.of();

  @Test
  void noPackageCycles() throws IOException {
    Graph g = Graph.of(MAIN);
    assertTrue(g.edges.size() > 5, "no packages found under " + MAIN);
    List<String> problems = new ArrayList<>();
    for (Set<String> cycle : g.cycles()) {
      StringBuilder b = new StringBuilder("packages " + cycle + " depend on each other:");
      for (String from : cycle) {
        for (String to : g.edges.get(from)) {
          if (cycle.contains(to)) {
            b.append("\n  ")
                .append(from)
                .append(" -> ")
                .append(to)
                .append(" (")
                .append(String.join(", ", g.why.get(from + " -> " + to)))
                .append(")");
          }
        }
      }
      problems.add(b.toString());
    }
    if (!problems.isEmpty()) {
      fail(String.join("\n", problems));
    }
  }

  @Test
  void forbiddenDependenciesAreAbsent() throws IOException {
    Graph g = Graph.of(MAIN);
    List<String> problems = new ArrayList<>();
    for (Map.Entry<String, String> rule : new TreeMap<>(FORBIDDEN).entrySet()) {
      String edge = rule.getKey();
      boolean present = g.why.containsKey(edge);
      if (present && !NOT_YET.contains(edge)) {
        problems.add(
            edge + " must not exist (" + rule.getValue() + "), named in " + g.why.get(edge));
      } else if (!present && NOT_YET.contains(edge)) {
        problems.add(
            edge
                + " is gone: remove it from PackageDependenciesTest.NOT_YET so that the rule"
                + " holds from now on");
      }
    }
    if (!problems.isEmpty()) {
      fail(String.join("\n", problems));
    }
  }

  @Test
  void mathDependsOnNoOtherPackage() throws IOException {
    assertEquals(Set.of(), Graph.of(MAIN).edges.getOrDefault("math", Set.of()));
  }

  /** The root package (Version, DaemonThreads) is used by every layer, so it may use none. */
  @Test
  void theRootPackageDependsOnNoOtherPackage() throws IOException {
    assertEquals(Set.of(), Graph.of(MAIN).edges.getOrDefault("(root)", Set.of()));
  }

  /**
   * DEVELOPERS.md's table of packages says, per package, every package it uses; packages it does
   * not list use none.
   */
  @Test
  void theDevelopersTableShowsEveryDependency() throws IOException {
    Graph g = Graph.of(MAIN);
    Map<String, Set<String>> documented = new TreeMap<>();
    Pattern row = Pattern.compile("^\\|\\s*`([\\w.]+)`\\s*\\|(.*)\\|\\s*$");
    Pattern name = Pattern.compile("`([\\w.]+)`");
    for (String line : Files.readAllLines(Path.of("DEVELOPERS.md"))) {
      Matcher r = row.matcher(line);
      if (r.matches() && g.edges.containsKey(r.group(1))) {
        Set<String> uses = new TreeSet<>();
        String cell = r.group(2).replaceAll("\\([^)]*\\)", ""); // asides name classes
        Matcher n = name.matcher(cell);
        while (n.find()) {
          uses.add(n.group(1));
        }
        if (cell.contains("the root")) {
          uses.add("(root)");
        }
        documented.put(r.group(1), uses);
      }
    }
    List<String> problems = new ArrayList<>();
    for (Map.Entry<String, Set<String>> e : g.edges.entrySet()) {
      Set<String> shown = documented.getOrDefault(e.getKey(), Set.of());
      if (!shown.equals(e.getValue())) {
        problems.add(
            "DEVELOPERS.md's package table: `"
                + e.getKey()
                + "` uses "
                + e.getValue()
                + ", the table says "
                + shown
                + " (fix its row, or add one)");
      }
    }
    if (!problems.isEmpty()) {
      fail(String.join("\n", problems));
    }
  }

  @Test
  void theReaderSeesQualifiedNamesAndEveryKindOfImport() {
    Graph g = new Graph();
    g.add(
        "a",
        "A.java",
        String.join(
            "\n",
            "package org.leversc.fiji.a;",
            "import org.leversc.fiji.b.B;",
            "import static org.leversc.fiji.c.C.f;",
            "import org.leversc.fiji.d.*;",
            "/** {@link org.leversc.fiji.e.sub.E} */",
            "class A { org.leversc.fiji.a.Same s; }"));
    g.add("b", "B.java", "package org.leversc.fiji.b;\nclass B { org.leversc.fiji.a.A a; }");
    assertEquals(Set.of("b", "c", "d", "e.sub"), g.edges.get("a"));
    assertEquals(List.of(Set.of("a", "b")), g.cycles());
  }

  /** Package → packages it depends on (names relative to the root package). */
  static final class Graph {
    private static final Pattern PACKAGE = Pattern.compile("(?m)^package\\s+([\\w.]+)\\s*;");
    private static final Pattern TYPE =
        Pattern.compile("\\b" + Pattern.quote(ROOT) + "((?:\\.[a-z]\\w*)*)\\.([A-Z]\\w*|\\*)");

    final Map<String, Set<String>> edges = new TreeMap<>();
    final Map<String, Set<String>> why = new TreeMap<>();

    static Graph of(Path sources) throws IOException {
      Graph g = new Graph();
      try (Stream<Path> files = Files.walk(sources)) {
        for (Path f : files.filter(p -> p.toString().endsWith(".java")).sorted().toList()) {
          String text = Files.readString(f);
          Matcher pm = PACKAGE.matcher(text);
          if (pm.find()) {
            g.add(relative(pm.group(1)), f.getFileName().toString(), text);
          }
        }
      }
      return g;
    }

    private static String relative(String pkg) {
      return pkg.equals(ROOT) ? "(root)" : pkg.substring(ROOT.length() + 1);
    }

    void add(String pkg, String file, String text) {
      edges.computeIfAbsent(pkg, k -> new TreeSet<>());
      Matcher m = TYPE.matcher(text);
      while (m.find()) {
        String to = m.group(1).isEmpty() ? "(root)" : m.group(1).substring(1);
        if (!to.equals(pkg)) {
          edges.get(pkg).add(to);
          why.computeIfAbsent(pkg + " -> " + to, k -> new TreeSet<>()).add(file);
        }
      }
    }

    /** The strongly connected components of more than one package (Tarjan). */
    List<Set<String>> cycles() {
      Map<String, Integer> index = new HashMap<>();
      Map<String, Integer> low = new HashMap<>();
      Deque<String> stack = new ArrayDeque<>();
      Set<String> onStack = new TreeSet<>();
      List<Set<String>> out = new ArrayList<>();
      for (String v : edges.keySet()) {
        if (!index.containsKey(v)) {
          connect(v, index, low, stack, onStack, out);
        }
      }
      return out;
    }

    private void connect(
        String v,
        Map<String, Integer> index,
        Map<String, Integer> low,
        Deque<String> stack,
        Set<String> onStack,
        List<Set<String>> out) {
      index.put(v, index.size());
      low.put(v, index.get(v));
      stack.push(v);
      onStack.add(v);
      for (String w : edges.getOrDefault(v, Set.of())) {
        if (!index.containsKey(w)) {
          connect(w, index, low, stack, onStack, out);
          low.put(v, Math.min(low.get(v), low.get(w)));
        } else if (onStack.contains(w)) {
          low.put(v, Math.min(low.get(v), index.get(w)));
        }
      }
      if (low.get(v).equals(index.get(v))) {
        Set<String> component = new TreeSet<>();
        String w;
        do {
          w = stack.pop();
          onStack.remove(w);
          component.add(w);
        } while (!w.equals(v));
        if (component.size() > 1) {
          out.add(component);
        }
      }
    }
  }
}
