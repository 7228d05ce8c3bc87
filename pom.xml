<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 http://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <groupId>org.leversc</groupId>
  <artifactId>leversc-fiji</artifactId>
  <version>0.1.0-SNAPSHOT</version>
  <packaging>jar</packaging>

  <name>Leversc Viewer for Fiji</name>
  <description>GPU volume rendering of multichannel 3-D microscopy images in Fiji, scriptable over HTTP.</description>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <!-- Versions of what Fiji ships (as pinned by pom-scijava 39.0.0): compiled against, never bundled. -->
    <ij.version>1.54g</ij.version>
    <scijava-common.version>2.99.0</scijava-common.version>
    <imglib2.version>7.1.2</imglib2.version>
    <jogl.version>2.6.0</jogl.version>
    <jackson.version>2.17.2</jackson.version>
    <groovy.version>4.0.24</groovy.version>
    <!-- Bundled (and relocated in the plugin jar): Fiji does not ship these. -->
    <javalin.version>6.7.0</javalin.version>
    <!-- The http(s) store's client (volume.zarr.HttpStore): the Jetty Javalin brings, so that one
         relocated Jetty serves both. Change it with javalin.version. -->
    <jetty.version>11.0.25</jetty.version>
    <slf4j.version>2.0.16</slf4j.version>
    <!-- OME-Zarr chunk codecs (volume.zarr): zstd through JNI (bundled as it is, not relocated:
         its native methods are bound to its package name), LZ4 in pure Java (relocated). -->
    <zstd-jni.version>1.5.7-28</zstd-jni.version>
    <lz4-java.version>1.14.1</lz4-java.version>
    <junit.version>5.10.2</junit.version>
    <!-- Set by scripts/test so that GL tests fail, rather than skip, where no GL can be had. -->
    <leversc.requireGL>false</leversc.requireGL>
    <!-- Set by scripts/test so that the zarr-python fixture test fails, rather than skips, where
         .venv has no zarr. -->
    <leversc.requireZarrPython>false</leversc.requireZarrPython>
  </properties>

  <dependencies>
    <dependency>
      <groupId>net.imagej</groupId>
      <artifactId>ij</artifactId>
      <version>${ij.version}</version>
      <scope>provided</scope>
    </dependency>
    <dependency>
      <groupId>org.scijava</groupId>
      <artifactId>scijava-common</artifactId>
      <version>${scijava-common.version}</version>
      <scope>provided</scope>
    </dependency>
    <dependency>
      <groupId>net.imglib2</groupId>
      <artifactId>imglib2</artifactId>
      <version>${imglib2.version}</version>
      <scope>provided</scope>
    </dependency>
    <dependency>
      <groupId>org.jogamp.jogl</groupId>
      <artifactId>jogl-all-main</artifactId>
      <version>${jogl.version}</version>
      <scope>provided</scope>
    </dependency>
    <dependency>
      <groupId>org.jogamp.gluegen</groupId>
      <artifactId>gluegen-rt-main</artifactId>
      <version>${jogl.version}</version>
      <scope>provided</scope>
    </dependency>
    <dependency>
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
      <version>${jackson.version}</version>
      <scope>provided</scope>
    </dependency>
    <dependency>
      <!-- Runs the Groovy examples outside Fiji (ScriptRunner); Fiji ships Groovy itself. -->
      <groupId>org.apache.groovy</groupId>
      <artifactId>groovy</artifactId>
      <version>${groovy.version}</version>
      <scope>provided</scope>
    </dependency>
    <dependency>
      <groupId>io.javalin</groupId>
      <artifactId>javalin</artifactId>
      <version>${javalin.version}</version>
    </dependency>
    <dependency>
      <groupId>org.eclipse.jetty</groupId>
      <artifactId>jetty-client</artifactId>
      <version>${jetty.version}</version>
    </dependency>
    <dependency>
      <groupId>com.github.luben</groupId>
      <artifactId>zstd-jni</artifactId>
      <version>${zstd-jni.version}</version>
    </dependency>
    <dependency>
      <!-- The maintained continuation of org.lz4:lz4-java (same packages). -->
      <groupId>at.yawk.lz4</groupId>
      <artifactId>lz4-java</artifactId>
      <version>${lz4-java.version}</version>
    </dependency>
    <dependency>
      <groupId>org.slf4j</groupId>
      <artifactId>slf4j-api</artifactId>
      <version>${slf4j.version}</version>
      <scope>provided</scope>
    </dependency>
    <dependency>
      <!-- Logging for the standalone launcher only; Fiji brings its own SLF4J provider. -->
      <groupId>org.slf4j</groupId>
      <artifactId>slf4j-simple</artifactId>
      <version>${slf4j.version}</version>
      <scope>provided</scope>
    </dependency>

    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <version>${junit.version}</version>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <resources>
      <resource>
        <directory>src/main/resources</directory>
        <filtering>false</filtering>
        <excludes>
          <exclude>org/leversc/fiji/version.properties</exclude>
        </excludes>
      </resource>
      <resource>
        <directory>src/main/resources</directory>
        <filtering>true</filtering>
        <includes>
          <include>org/leversc/fiji/version.properties</include>
        </includes>
      </resource>
    </resources>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <version>3.13.0</version>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-resources-plugin</artifactId>
        <version>3.3.1</version>
        <configuration>
          <propertiesEncoding>UTF-8</propertiesEncoding>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <version>3.2.5</version>
        <configuration>
          <systemPropertyVariables>
            <leversc.requireGL>${leversc.requireGL}</leversc.requireGL>
            <leversc.requireZarrPython>${leversc.requireZarrPython}</leversc.requireZarrPython>
            <java.awt.headless>false</java.awt.headless>
            <!-- Settings tests save through SciJava's PrefService: keep them in the build. -->
            <java.util.prefs.userRoot>${project.build.directory}/prefs</java.util.prefs.userRoot>
          </systemPropertyVariables>
          <argLine>-Xmx4g</argLine>
          <trimStackTrace>false</trimStackTrace>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <version>3.4.1</version>
      </plugin>
      <plugin>
        <!-- The one formatter style: google-java-format. `mvn spotless:apply` formats. -->
        <groupId>com.diffplug.spotless</groupId>
        <artifactId>spotless-maven-plugin</artifactId>
        <version>2.43.0</version>
        <configuration>
          <java>
            <googleJavaFormat>
              <version>1.22.0</version>
              <style>GOOGLE</style>
            </googleJavaFormat>
          </java>
        </configuration>
      </plugin>
      <plugin>
        <!-- Writes the run-time class path (Fiji's libraries included) for the standalone launcher. -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-dependency-plugin</artifactId>
        <version>3.6.1</version>
        <executions>
          <execution>
            <id>launcher-classpath</id>
            <phase>compile</phase>
            <goals>
              <goal>build-classpath</goal>
            </goals>
            <configuration>
              <outputFile>${project.build.directory}/classpath.txt</outputFile>
              <includeScope>compile</includeScope>
            </configuration>
          </execution>
          <execution>
            <!-- The benchmarks (test sources) run on this. -->
            <id>test-classpath</id>
            <phase>test-compile</phase>
            <goals>
              <goal>build-classpath</goal>
            </goals>
            <configuration>
              <outputFile>${project.build.directory}/test-classpath.txt</outputFile>
              <includeScope>test</includeScope>
            </configuration>
          </execution>
          <execution>
            <!-- What Fiji provides: the plugin jar runs on exactly this (tests check it). -->
            <id>provided-classpath</id>
            <phase>compile</phase>
            <goals>
              <goal>build-classpath</goal>
            </goals>
            <configuration>
              <outputFile>${project.build.directory}/provided-classpath.txt</outputFile>
              <includeScope>provided</includeScope>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <!-- One plugin jar for Fiji.app/plugins: our classes plus Javalin, Jetty (server and the
             http store's client) and Kotlin,
             relocated so they cannot clash with anything Fiji or another plugin brings; LZ4
             relocated too (used in pure Java, its native libraries left out). zstd-jni is
             bundled as it is: its JNI methods are bound to the package com.github.luben.zstd,
             so a relocated copy could not load its native library. -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-shade-plugin</artifactId>
        <version>3.5.3</version>
        <executions>
          <execution>
            <phase>package</phase>
            <goals>
              <goal>shade</goal>
            </goals>
            <configuration>
              <createDependencyReducedPom>false</createDependencyReducedPom>
              <relocations>
                <relocation>
                  <pattern>io.javalin</pattern>
                  <shadedPattern>org.leversc.fiji.shaded.javalin</shadedPattern>
                </relocation>
                <relocation>
                  <pattern>org.eclipse.jetty</pattern>
                  <shadedPattern>org.leversc.fiji.shaded.jetty</shadedPattern>
                </relocation>
                <relocation>
                  <pattern>jakarta.servlet</pattern>
                  <shadedPattern>org.leversc.fiji.shaded.jakarta.servlet</shadedPattern>
                </relocation>
                <relocation>
                  <pattern>kotlin</pattern>
                  <shadedPattern>org.leversc.fiji.shaded.kotlin</shadedPattern>
                </relocation>
                <relocation>
                  <pattern>org.jetbrains.annotations</pattern>
                  <shadedPattern>org.leversc.fiji.shaded.jetbrains.annotations</shadedPattern>
                </relocation>
                <relocation>
                  <pattern>net.jpountz</pattern>
                  <shadedPattern>org.leversc.fiji.shaded.lz4</shadedPattern>
                </relocation>
                <relocation>
                  <pattern>org.intellij.lang.annotations</pattern>
                  <shadedPattern>org.leversc.fiji.shaded.intellij.annotations</shadedPattern>
                </relocation>
              </relocations>
              <transformers>
                <transformer
                    implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer"/>
              </transformers>
              <filters>
                <filter>
                  <artifact>*:*</artifact>
                  <excludes>
                    <exclude>META-INF/*.SF</exclude>
                    <exclude>META-INF/*.DSA</exclude>
                    <exclude>META-INF/*.RSA</exclude>
                    <exclude>module-info.class</exclude>
                    <exclude>META-INF/versions/*/module-info.class</exclude>
                    <exclude>META-INF/*.kotlin_module</exclude>
                    <!-- Servlet and JSP schemas and Jetty's directory-listing style: unused. -->
                    <exclude>javax/servlet/**</exclude>
                    <exclude>jetty-dir.css</exclude>
                  </excludes>
                </filter>
                <filter>
                  <!-- LZ4's JNI libraries: never loaded (the reader uses its Java decoder). -->
                  <artifact>at.yawk.lz4:lz4-java</artifact>
                  <excludes>
                    <exclude>net/jpountz/util/darwin/**</exclude>
                    <exclude>net/jpountz/util/linux/**</exclude>
                    <exclude>net/jpountz/util/windows/**</exclude>
                  </excludes>
                </filter>
                <filter>
                  <!-- zstd-jni's native libraries for the platforms Fiji runs on, only. -->
                  <artifact>com.github.luben:zstd-jni</artifact>
                  <excludes>
                    <exclude>aix/**</exclude>
                    <exclude>freebsd/**</exclude>
                    <exclude>linux/arm/**</exclude>
                    <exclude>linux/i386/**</exclude>
                    <exclude>linux/loongarch64/**</exclude>
                    <exclude>linux/mips64/**</exclude>
                    <exclude>linux/ppc64/**</exclude>
                    <exclude>linux/ppc64le/**</exclude>
                    <exclude>linux/riscv64/**</exclude>
                    <exclude>linux/s390x/**</exclude>
                    <exclude>win/x86/**</exclude>
                  </excludes>
                </filter>
              </filters>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
