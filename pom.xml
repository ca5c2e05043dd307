<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 http://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <groupId>org.treps</groupId>
  <artifactId>treps</artifactId>
  <version>0.1.0-SNAPSHOT</version>
  <name>TRePS - Thick Realistic Paint Surfaces</name>
  <description>Builds impasto height and normal maps from stroke paintings and shows them lit in 3D.</description>

  <properties>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <maven.compiler.release>17</maven.compiler.release>
    <java3d.version>1.7.2</java3d.version>
    <jogl.version>2.6.0</jogl.version>
    <opencv.version>4.9.0-0</opencv.version>
    <lwjgl.version>3.4.3</lwjgl.version>
    <lwjgl.natives>natives-linux</lwjgl.natives>
    <junit.version>6.1.3</junit.version>
    <jmh.version>1.37</jmh.version>
    <commonmark.version>0.33.0</commonmark.version>
    <!-- JOGL and Java 3D reach into AWT internals; Java 17 needs them opened. Shared by ./treps and Surefire. -->
    <treps.jvm.opens>--add-exports java.base/java.lang=ALL-UNNAMED --add-exports java.desktop/sun.awt=ALL-UNNAMED --add-exports java.desktop/sun.java2d=ALL-UNNAMED --add-opens java.desktop/sun.awt=ALL-UNNAMED --add-opens java.desktop/sun.java2d=ALL-UNNAMED --add-opens java.desktop/java.awt=ALL-UNNAMED</treps.jvm.opens>
    <treps.test.heavy>false</treps.test.heavy>
    <treps.soak.minutes>10</treps.soak.minutes>
    <!-- a test fork that hangs (a native lock never released) ends the run red after this long instead of holding CI
         for its whole 90 minutes; the whole suite takes 4-9 min here. The heavy profile runs for hours and sets 0 (none). -->
    <treps.fork.timeout>1800</treps.fork.timeout>
  </properties>

  <dependencyManagement>
    <dependencies>
      <!-- every JUnit artifact at one version: Jazzer's own JUnit Platform 1.9 would otherwise shadow Jupiter's -->
      <dependency>
        <groupId>org.junit</groupId>
        <artifactId>junit-bom</artifactId>
        <version>${junit.version}</version>
        <type>pom</type>
        <scope>import</scope>
      </dependency>
      <dependency>
        <groupId>org.lwjgl</groupId>
        <artifactId>lwjgl-bom</artifactId>
        <version>${lwjgl.version}</version>
        <type>pom</type>
        <scope>import</scope>
      </dependency>
    </dependencies>
  </dependencyManagement>

  <dependencies>
    <!-- command line: picocli 4.7.7 is compiled from its single source file, src/vendor/java/picocli/CommandLine.java
         (execution compile-picocli below; docs/decisions/picocli-from-source.md), not taken as the jar -->
    <!-- chain files; its StAX/xpp3 jars would replace the JDK's hardened parser, so they stay out -->
    <dependency>
      <groupId>org.simpleframework</groupId>
      <artifactId>simple-xml</artifactId>
      <version>2.7.1</version>
      <exclusions>
        <exclusion><groupId>stax</groupId><artifactId>stax-api</artifactId></exclusion>
        <exclusion><groupId>stax</groupId><artifactId>stax</artifactId></exclusion>
        <exclusion><groupId>xpp3</groupId><artifactId>xpp3</artifactId></exclusion>
      </exclusions>
    </dependency>
    <!-- JSON (view states, kiosk status, Relight info.json, the GLB's JSON chunk): read and written only through
         org.treps.io.Json, with Gson's streaming reader and writer (no reflection); one jar, no dependencies -->
    <dependency>
      <groupId>com.google.code.gson</groupId>
      <artifactId>gson</artifactId>
      <version>2.15.0</version>
    </dependency>
    <!-- interactive 3D -->
    <dependency>
      <groupId>org.jogamp.java3d</groupId>
      <artifactId>java3d-core</artifactId>
      <version>${java3d.version}</version>
    </dependency>
    <dependency>
      <groupId>org.jogamp.java3d</groupId>
      <artifactId>java3d-utils</artifactId>
      <version>${java3d.version}</version>
    </dependency>
    <dependency>
      <groupId>org.jogamp.java3d</groupId>
      <artifactId>vecmath</artifactId>
      <version>${java3d.version}</version>
    </dependency>
    <!-- JOGL and its natives for Linux x86-64 only, the one platform the README supports (the *-main
         artifacts pulled in Android, macOS, Windows, FreeBSD and ARM natives: 16 jars nobody loads) -->
    <dependency>
      <groupId>org.jogamp.gluegen</groupId>
      <artifactId>gluegen-rt</artifactId>
      <version>${jogl.version}</version>
    </dependency>
    <dependency>
      <groupId>org.jogamp.gluegen</groupId>
      <artifactId>gluegen-rt</artifactId>
      <version>${jogl.version}</version>
      <classifier>natives-linux-amd64</classifier>
    </dependency>
    <dependency>
      <groupId>org.jogamp.jogl</groupId>
      <artifactId>jogl-all</artifactId>
      <version>${jogl.version}</version>
    </dependency>
    <dependency>
      <groupId>org.jogamp.jogl</groupId>
      <artifactId>jogl-all</artifactId>
      <version>${jogl.version}</version>
      <classifier>natives-linux-amd64</classifier>
    </dependency>
    <!-- headless rendering through OSMesa -->
    <dependency><groupId>org.lwjgl</groupId><artifactId>lwjgl</artifactId></dependency>
    <dependency><groupId>org.lwjgl</groupId><artifactId>lwjgl-glfw</artifactId></dependency>
    <dependency><groupId>org.lwjgl</groupId><artifactId>lwjgl-opengl</artifactId></dependency>
    <dependency><groupId>org.lwjgl</groupId><artifactId>lwjgl</artifactId><classifier>${lwjgl.natives}</classifier></dependency>
    <dependency><groupId>org.lwjgl</groupId><artifactId>lwjgl-glfw</artifactId><classifier>${lwjgl.natives}</classifier></dependency>
    <dependency><groupId>org.lwjgl</groupId><artifactId>lwjgl-opengl</artifactId><classifier>${lwjgl.natives}</classifier></dependency>
    <!-- head tracking -->
    <dependency>
      <groupId>org.openpnp</groupId>
      <artifactId>opencv</artifactId>
      <version>${opencv.version}</version>
    </dependency>
    <!-- look and feel -->
    <dependency>
      <groupId>com.formdev</groupId>
      <artifactId>flatlaf</artifactId>
      <version>3.8</version>
    </dependency>

    <!-- Help > User guide: docs/user-guide.md (in the jar) rendered as HTML; tables through the GFM extension -->
    <dependency>
      <groupId>org.commonmark</groupId>
      <artifactId>commonmark</artifactId>
      <version>${commonmark.version}</version>
    </dependency>
    <dependency>
      <groupId>org.commonmark</groupId>
      <artifactId>commonmark-ext-gfm-tables</artifactId>
      <version>${commonmark.version}</version>
    </dependency>

    <!-- tests -->
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.assertj</groupId>
      <artifactId>assertj-core</artifactId>
      <version>3.27.7</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.assertj</groupId>
      <artifactId>assertj-swing-junit</artifactId>
      <version>3.17.1</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>com.tngtech.archunit</groupId>
      <artifactId>archunit-junit5</artifactId>
      <version>1.5.0</version>
      <scope>test</scope>
    </dependency>
    <!-- coverage-guided fuzzing of the stroke-file and chain readers; plain runs replay the seed corpus only -->
    <dependency>
      <groupId>com.code-intelligence</groupId>
      <artifactId>jazzer-junit</artifactId>
      <version>0.30.0</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.openjdk.jmh</groupId>
      <artifactId>jmh-core</artifactId>
      <version>${jmh.version}</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.openjdk.jmh</groupId>
      <artifactId>jmh-generator-annprocess</artifactId>
      <version>${jmh.version}</version>
      <scope>test</scope>
    </dependency>
    <!-- only for MeshLibraryBenchmark: JTS's Delaunay triangulation timed on the points our greedy insertion keeps
         (docs/decisions/mesh-greedy-insertion.md); nothing in main uses it -->
    <dependency>
      <groupId>org.locationtech.jts</groupId>
      <artifactId>jts-core</artifactId>
      <version>1.20.0</version>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <finalName>treps</finalName>
    <resources>
      <resource><directory>src/main/resources</directory></resource>
      <!-- the shader and cascade folders live at the top level and ship on the classpath under the same names -->
      <resource><directory>shaders</directory><targetPath>shaders</targetPath></resource>
      <resource><directory>cascades</directory><targetPath>cascades</targetPath></resource>
      <!-- the docs and the user guide's screenshots, for Help > User guide (org.treps.io.guide.GuidePages) -->
      <resource>
        <directory>docs</directory>
        <targetPath>docs</targetPath>
        <includes><include>*.md</include><include>images/ui-*.png</include></includes>
      </resource>
      <!-- picocli's licence travels with its classes (compiled from src/vendor) in the jar -->
      <resource>
        <directory>src/vendor</directory>
        <includes><include>LICENSE-picocli.txt</include></includes>
        <targetPath>META-INF</targetPath>
      </resource>
    </resources>
    <pluginManagement>
      <plugins>
        <plugin><artifactId>maven-clean-plugin</artifactId><version>3.5.0</version></plugin>
        <plugin><artifactId>maven-resources-plugin</artifactId><version>3.5.0</version></plugin>
        <plugin><artifactId>maven-compiler-plugin</artifactId><version>3.16.0</version></plugin>
        <plugin><artifactId>maven-surefire-plugin</artifactId><version>3.6.1</version></plugin>
        <plugin><artifactId>maven-failsafe-plugin</artifactId><version>3.6.1</version></plugin>
        <plugin><artifactId>maven-jar-plugin</artifactId><version>3.5.1</version></plugin>
        <plugin><artifactId>maven-dependency-plugin</artifactId><version>3.11.0</version></plugin>
        <plugin><artifactId>maven-install-plugin</artifactId><version>3.2.0</version></plugin>
        <plugin><artifactId>maven-deploy-plugin</artifactId><version>3.2.0</version></plugin>
        <plugin><artifactId>maven-site-plugin</artifactId><version>3.22.0</version></plugin>
        <plugin><groupId>org.codehaus.mojo</groupId><artifactId>exec-maven-plugin</artifactId><version>3.6.4</version></plugin>
        <plugin><artifactId>maven-antrun-plugin</artifactId><version>3.2.0</version></plugin>
      </plugins>
    </pluginManagement>
    <plugins>
      <plugin>
        <artifactId>maven-compiler-plugin</artifactId>
        <configuration>
          <release>17</release>
          <compilerArgs>
            <arg>-Xlint:all,-processing,-serial,-options</arg>
          </compilerArgs>
        </configuration>
        <executions>
          <!-- picocli's own source (Apache-2.0, unchanged from the 4.7.7 sources jar) as Java 17 class files, which the
               launcher's AOT cache can hold (the jar's are Java 5: loaded and verified again at every start). Compiled
               before the project's code, into the same classes folder; its warnings are picocli's, not ours. -->
          <execution>
            <id>compile-picocli</id>
            <phase>process-sources</phase>
            <goals><goal>compile</goal></goals>
            <configuration>
              <compileSourceRoots>
                <compileSourceRoot>${project.basedir}/src/vendor/java</compileSourceRoot>
              </compileSourceRoots>
              <compilerArgs combine.self="override">
                <arg>-nowarn</arg>
                <arg>-Xlint:none</arg>
              </compilerArgs>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <artifactId>maven-surefire-plugin</artifactId>
        <configuration>
          <enableAssertions>true</enableAssertions>
          <!-- java.util is opened for AssertJ Swing's window monitor, whose timer task reads TimerTask's state by
               reflection; closed, every task threw InaccessibleObjectException and no window left "pending" -->
          <argLine>-Xmx2g ${treps.jvm.opens} --add-opens java.base/java.util=ALL-UNNAMED -Djava.awt.headless=false</argLine>
          <redirectTestOutputToFile>true</redirectTestOutputToFile>
          <trimStackTrace>false</trimStackTrace>
          <forkedProcessTimeoutInSeconds>${treps.fork.timeout}</forkedProcessTimeoutInSeconds>
          <systemPropertyVariables>
            <treps.test.heavy>${treps.test.heavy}</treps.test.heavy>
            <treps.noGui>true</treps.noGui>
            <!-- the kiosk's default log goes under target/, never into the tester's ~/.local/state -->
            <treps.state.dir>${project.build.directory}/test-state</treps.state.dir>
            <treps.soak.minutes>${treps.soak.minutes}</treps.soak.minutes>
            <!-- classes run from target/classes have no manifest: the same pom version, for TrepsVersion -->
            <treps.version>${project.version}</treps.version>
          </systemPropertyVariables>
          <!-- OpenCV's native logger writes warnings (no camera at an index) straight to stderr; tests print nothing -->
          <environmentVariables>
            <OPENCV_LOG_LEVEL>OFF</OPENCV_LOG_LEVEL>
          </environmentVariables>
          <excludes>
            <exclude>**/bench/**</exclude>
            <!-- the soak test runs for ten minutes or more: mvn -Psoak test, or scripts/soak-kiosk.sh -->
            <exclude>**/*SoakTest.java</exclude>
          </excludes>
          <!-- Jazzer instruments every class loaded after it starts and logs each one on stderr: fuzz tests get their own JVM -->
          <excludedGroups>fuzz</excludedGroups>
          <!-- no retries anywhere: a test that fails once is a bug to fix. The robot-driven GUI tests act through
               their components on the event thread and wait on conditions (docs/robustness.md, "Flakes found") -->
        </configuration>
        <executions>
          <execution>
            <id>fuzz-regression</id>
            <goals><goal>test</goal></goals>
            <configuration>
              <groups>fuzz</groups>
              <!-- Jazzer's agent appends to the boot class path, where the JVM's class-data sharing cannot follow: off,
                   so the JVM does not warn about it on the console -->
              <argLine>-Xmx2g ${treps.jvm.opens} --add-opens java.base/java.util=ALL-UNNAMED -Djava.awt.headless=false -Xshare:off</argLine>
              <excludedGroups combine.self="override"/>
              <failIfNoSpecifiedTests>false</failIfNoSpecifiedTests>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <!-- *IT tests run after the jar is made: PackageIT packages it (scripts/package.sh), installs and removes it -->
      <plugin>
        <artifactId>maven-failsafe-plugin</artifactId>
        <configuration>
          <enableAssertions>true</enableAssertions>
          <redirectTestOutputToFile>true</redirectTestOutputToFile>
          <trimStackTrace>false</trimStackTrace>
          <systemPropertyVariables>
            <treps.version>${project.version}</treps.version>
          </systemPropertyVariables>
        </configuration>
        <executions>
          <execution>
            <goals><goal>integration-test</goal><goal>verify</goal></goals>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <artifactId>maven-jar-plugin</artifactId>
        <configuration>
          <archive>
            <manifest>
              <mainClass>org.treps.cli.Main</mainClass>
              <!-- Implementation-Version: the one version string (org.treps.model.TrepsVersion) -->
              <addDefaultImplementationEntries>true</addDefaultImplementationEntries>
              <addClasspath>true</addClasspath>
              <classpathPrefix>lib/</classpathPrefix>
            </manifest>
            <manifestEntries>
              <!-- same openings as treps.jvm.opens, for `java -jar` -->
              <Add-Exports>java.base/java.lang java.desktop/sun.awt java.desktop/sun.java2d</Add-Exports>
              <Add-Opens>java.desktop/sun.awt java.desktop/sun.java2d java.desktop/java.awt</Add-Opens>
            </manifestEntries>
          </archive>
        </configuration>
      </plugin>
      <plugin>
        <artifactId>maven-dependency-plugin</artifactId>
        <executions>
          <execution>
            <id>copy-runtime-libs</id>
            <phase>package</phase>
            <goals><goal>copy-dependencies</goal></goals>
            <configuration>
              <includeScope>runtime</includeScope>
              <outputDirectory>${project.build.directory}/lib</outputDirectory>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <!-- bash and zsh completion and the man pages, from the command model (org.treps.cli.ShellFiles), into
           target/shell; the package (scripts/package.sh) installs them -->
      <plugin>
        <groupId>org.codehaus.mojo</groupId>
        <artifactId>exec-maven-plugin</artifactId>
        <executions>
          <execution>
            <id>shell-files</id>
            <phase>package</phase>
            <goals><goal>java</goal></goals>
            <configuration>
              <mainClass>org.treps.cli.ShellFiles</mainClass>
              <arguments><argument>${project.build.directory}/shell</argument></arguments>
              <cleanupDaemonThreads>false</cleanupDaemonThreads>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <!-- The OpenCV jar carries natives for seven platforms (110 MB); the copy in target/lib keeps the
           Linux x86-64 one, the platform the README supports, and the Java classes, so that
           nu.pattern.OpenCV.loadLocally() finds its library as before. Skipped once trimmed. Tests run
           against the untouched jar in the local repository. -->
      <plugin>
        <artifactId>maven-antrun-plugin</artifactId>
        <executions>
          <execution>
            <id>trim-opencv-natives</id>
            <phase>package</phase>
            <goals><goal>run</goal></goals>
            <configuration>
              <target xmlns:if="ant:if">
                <property name="opencv.jar" value="${project.build.directory}/lib/opencv-${opencv.version}.jar"/>
                <condition property="opencv.untrimmed">
                  <resourcecount when="greater" count="0">
                    <zipfileset src="${opencv.jar}" includes="nu/pattern/opencv/osx/**,nu/pattern/opencv/windows/**"/>
                  </resourcecount>
                </condition>
                <zip if:set="opencv.untrimmed" destfile="${project.build.directory}/opencv-trimmed.jar">
                  <zipfileset src="${opencv.jar}"
                              excludes="nu/pattern/opencv/osx/**,nu/pattern/opencv/windows/**,nu/pattern/opencv/linux/ARMv7/**,nu/pattern/opencv/linux/ARMv8/**"/>
                </zip>
                <move if:set="opencv.untrimmed" file="${project.build.directory}/opencv-trimmed.jar" tofile="${opencv.jar}"/>
              </target>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>

  <profiles>
    <!-- JMH benchmarks live under src/test/java/org/treps/bench; `mvn -Pbench test-compile exec:exec` runs them -->
    <profile>
      <id>bench</id>
      <build>
        <plugins>
          <plugin>
            <groupId>org.codehaus.mojo</groupId>
            <artifactId>exec-maven-plugin</artifactId>
            <configuration>
              <executable>java</executable>
              <classpathScope>test</classpathScope>
              <!-- a command line (not <arguments>) so JMH options in bench.args split into separate arguments -->
              <commandlineArgs>-classpath %classpath org.openjdk.jmh.Main ${bench.args}</commandlineArgs>
            </configuration>
          </plugin>
        </plugins>
      </build>
      <properties>
        <bench.args>org.treps.bench</bench.args>
      </properties>
    </profile>
    <!-- the kiosk soak test alone (docs/performance.md): mvn -Psoak test; an hour with -Psoak,heavy -->
    <profile>
      <id>soak</id>
      <properties>
        <!-- the rig with room light instead: -Dtreps.soak.test=RigKioskSoakTest, as scripts/soak-kiosk.sh rig does -->
        <treps.soak.test>KioskSoakTest</treps.soak.test>
      </properties>
      <build>
        <plugins>
          <plugin>
            <artifactId>maven-surefire-plugin</artifactId>
            <configuration>
              <!-- naming the test overrides the excludes above -->
              <test>${treps.soak.test}</test>
              <failIfNoSpecifiedTests>false</failIfNoSpecifiedTests>
            </configuration>
          </plugin>
        </plugins>
      </build>
    </profile>
    <!-- long stress variants: mvn verify -Pheavy -->
    <profile>
      <id>heavy</id>
      <properties>
        <treps.test.heavy>true</treps.test.heavy>
        <treps.fork.timeout>0</treps.fork.timeout>
      </properties>
    </profile>
  </profiles>
</project>
