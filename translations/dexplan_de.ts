<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>dexplan::app::MainWindow</name>
    <message>
        <source>Left drag: orbit; middle or Shift+left drag: pan; wheel: zoom; Ctrl+click: add a waypoint</source>
        <translation>Linke Maustaste ziehen: drehen; mittlere oder Umschalt+links ziehen: verschieben; Rad: zoomen; Strg+Klick: Wegpunkt hinzufügen</translation>
    </message>
    <message>
        <source>Waypoint %1: Δ = (%2, %3, %4) mm</source>
        <translation>Wegpunkt %1: Δ = (%2, %3, %4) mm</translation>
    </message>
    <message>
        <source>, about %1 s left</source>
        <translation>, noch etwa %1 s</translation>
    </message>
    <message>
        <source>Planning failed</source>
        <translation>Planung fehlgeschlagen</translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation>&amp;Neu</translation>
    </message>
    <message>
        <source>Start a new task</source>
        <translation>Eine neue Aufgabe beginnen</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>Ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>Open a task file</source>
        <translation>Eine Aufgabendatei öffnen</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <source>Save the task</source>
        <translation>Die Aufgabe speichern</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Speichern &amp;unter…</translation>
    </message>
    <message>
        <source>Save the task under a new name</source>
        <translation>Die Aufgabe unter einem neuen Namen speichern</translation>
    </message>
    <message>
        <source>&amp;Export View Image…</source>
        <translation>Ansicht als Bild &amp;exportieren…</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>Save the 3-D view as an image</source>
        <translation>Die 3-D-Ansicht als Bild speichern</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>Quit Dexplan</source>
        <translation>Dexplan beenden</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>Undo the last edit</source>
        <translation>Die letzte Änderung rückgängig machen</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <source>Redo the edit undone last</source>
        <translation>Die zuletzt rückgängig gemachte Änderung wiederherstellen</translation>
    </message>
    <message>
        <source>&amp;Delete Waypoint</source>
        <translation>Wegpunkt &amp;löschen</translation>
    </message>
    <message>
        <source>Delete the selected waypoint</source>
        <translation>Den ausgewählten Wegpunkt löschen</translation>
    </message>
    <message>
        <source>&amp;Fit All</source>
        <translation>&amp;Alles zeigen</translation>
    </message>
    <message>
        <source>F</source>
        <translation>F</translation>
    </message>
    <message>
        <source>Show the whole scene</source>
        <translation>Die ganze Szene zeigen</translation>
    </message>
    <message>
        <source>F&amp;ront</source>
        <translation>&amp;Vorne</translation>
    </message>
    <message>
        <source>1</source>
        <translation>1</translation>
    </message>
    <message>
        <source>Look along +y</source>
        <translation>Blick entlang +y</translation>
    </message>
    <message>
        <source>&amp;Side</source>
        <translation>&amp;Seite</translation>
    </message>
    <message>
        <source>2</source>
        <translation>2</translation>
    </message>
    <message>
        <source>Look along −x</source>
        <translation>Blick entlang −x</translation>
    </message>
    <message>
        <source>&amp;Top</source>
        <translation>&amp;Oben</translation>
    </message>
    <message>
        <source>3</source>
        <translation>3</translation>
    </message>
    <message>
        <source>Look down −z</source>
        <translation>Blick nach unten entlang −z</translation>
    </message>
    <message>
        <source>&amp;Isometric</source>
        <translation>&amp;Isometrisch</translation>
    </message>
    <message>
        <source>4</source>
        <translation>4</translation>
    </message>
    <message>
        <source>Look from an oblique corner</source>
        <translation>Blick schräg von einer Ecke</translation>
    </message>
    <message>
        <source>&amp;2-D Mode</source>
        <translation>&amp;2-D-Modus</translation>
    </message>
    <message>
        <source>5</source>
        <translation>5</translation>
    </message>
    <message>
        <source>Orthographic view of the x–y plane, rotation locked</source>
        <translation>Orthografische Ansicht der x–y-Ebene, Drehen gesperrt</translation>
    </message>
    <message>
        <source>Point &amp;Shell</source>
        <translation>&amp;Punkthülle</translation>
    </message>
    <message>
        <source>S</source>
        <translation>S</translation>
    </message>
    <message>
        <source>Show the object&apos;s point shell with its inward normals</source>
        <translation>Die Punkthülle des Objekts mit ihren nach innen zeigenden Normalen zeigen</translation>
    </message>
    <message>
        <source>&amp;Workspace</source>
        <translation>&amp;Arbeitsraum</translation>
    </message>
    <message>
        <source>W</source>
        <translation>W</translation>
    </message>
    <message>
        <source>Show where each used fingertip can reach</source>
        <translation>Zeigen, wohin jede benutzte Fingerspitze reicht</translation>
    </message>
    <message>
        <source>Friction &amp;Cones</source>
        <translation>&amp;Reibkegel</translation>
    </message>
    <message>
        <source>C</source>
        <translation>C</translation>
    </message>
    <message>
        <source>Show the friction cones at the contacts</source>
        <translation>Die Reibkegel an den Kontakten zeigen</translation>
    </message>
    <message>
        <source>&amp;Waypoint Ghosts</source>
        <translation>Objekt an den &amp;Wegpunkten</translation>
    </message>
    <message>
        <source>G</source>
        <translation>G</translation>
    </message>
    <message>
        <source>Show the object at each waypoint</source>
        <translation>Das Objekt an jedem Wegpunkt zeigen</translation>
    </message>
    <message>
        <source>Result &amp;Markers</source>
        <translation>Ergebnis&amp;marken</translation>
    </message>
    <message>
        <source>M</source>
        <translation>M</translation>
    </message>
    <message>
        <source>Show the planned start poses coloured by penalty</source>
        <translation>Die geplanten Startposen nach ihrer Strafe eingefärbt zeigen</translation>
    </message>
    <message>
        <source>&amp;Plan</source>
        <translation>&amp;Planen</translation>
    </message>
    <message>
        <source>Ctrl+R</source>
        <translation>Ctrl+R</translation>
    </message>
    <message>
        <source>Plan the task: search start poses and grasps</source>
        <translation>Die Aufgabe planen: Startposen und Griffe suchen</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>Ab&amp;brechen</translation>
    </message>
    <message>
        <source>Esc</source>
        <translation>Esc</translation>
    </message>
    <message>
        <source>Stop planning and keep what was found</source>
        <translation>Die Planung anhalten und das bisher Gefundene behalten</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>&amp;Einstellungen…</translation>
    </message>
    <message>
        <source>Language and planner settings</source>
        <translation>Sprache und Einstellungen des Planers</translation>
    </message>
    <message>
        <source>&amp;About Dexplan</source>
        <translation>Ü&amp;ber Dexplan</translation>
    </message>
    <message>
        <source>About this program</source>
        <translation>Über dieses Programm</translation>
    </message>
    <message>
        <source>Cancel Contact Placement</source>
        <translation>Setzen des Kontakts abbrechen</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>Open &amp;Sample</source>
        <translation>&amp;Beispiel öffnen</translation>
    </message>
    <message>
        <source>Recent &amp;Files</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Add Waypoint</source>
        <translation>Wegpunkt &amp;hinzufügen</translation>
    </message>
    <message>
        <source>Append a waypoint continuing the path</source>
        <translation>Einen Wegpunkt anhängen, der den Pfad fortsetzt</translation>
    </message>
    <message>
        <source>Add &amp;Grasp</source>
        <translation>&amp;Griff hinzufügen</translation>
    </message>
    <message>
        <source>Add a candidate grasp and pick its contacts on the object</source>
        <translation>Einen Kandidatengriff hinzufügen und seine Kontakte auf dem Objekt wählen</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Panels</source>
        <translation>&amp;Bereiche</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Haupt</translation>
    </message>
    <message>
        <source>Via point </source>
        <translation>Zwischenpunkt </translation>
    </message>
    <message>
        <source>Via point of the candidate shown</source>
        <translation>Zwischenpunkt des gezeigten Kandidaten</translation>
    </message>
    <message>
        <source>Step the shown candidate along its motion</source>
        <translation>Den gezeigten Kandidaten entlang seiner Bewegung schrittweise zeigen</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>Abspielen</translation>
    </message>
    <message>
        <source>Animate the shown candidate along its motion</source>
        <translation>Den gezeigten Kandidaten entlang seiner Bewegung animieren</translation>
    </message>
    <message>
        <source>Task</source>
        <translation>Aufgabe</translation>
    </message>
    <message>
        <source>Motion and Load</source>
        <translation>Bewegung und Last</translation>
    </message>
    <message>
        <source>&lt;opened&gt;</source>
        <translation>&lt;geöffnet&gt;</translation>
    </message>
    <message>
        <source>History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>Ergebnisse</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <source>%1[*] — Dexplan</source>
        <translation>%1[*] — Dexplan</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(keine)</translation>
    </message>
    <message>
        <source>&amp;Clear List</source>
        <translation>Liste &amp;leeren</translation>
    </message>
    <message>
        <source>(no samples found)</source>
        <translation>(keine Beispiele gefunden)</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <source>The task has unsaved changes. Save them first?</source>
        <translation>Die Aufgabe hat ungespeicherte Änderungen. Zuerst speichern?</translation>
    </message>
    <message>
        <source>New task: choose the hand and the object in the Task panel, or drop files on the window</source>
        <translation>Neue Aufgabe: Hand und Objekt im Bereich Aufgabe wählen oder Dateien auf das Fenster ziehen</translation>
    </message>
    <message>
        <source>Open task</source>
        <translation>Aufgabe öffnen</translation>
    </message>
    <message>
        <source>Task files (*.json);;All files (*)</source>
        <translation>Aufgabendateien (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Cannot open task</source>
        <translation>Aufgabe kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Cannot open %1:
%2</source>
        <translation>%1 kann nicht geöffnet werden:
%2</translation>
    </message>
    <message>
        <source>Task opened with problems</source>
        <translation>Aufgabe mit Problemen geöffnet</translation>
    </message>
    <message>
        <source>Opened %1 — press Plan (Ctrl+R) to plan it</source>
        <translation>%1 geöffnet — Planen (Strg+R) drücken, um sie zu planen</translation>
    </message>
    <message>
        <source>Save task</source>
        <translation>Aufgabe speichern</translation>
    </message>
    <message>
        <source>Task files (*.json)</source>
        <translation>Aufgabendateien (*.json)</translation>
    </message>
    <message>
        <source>Cannot save task</source>
        <translation>Aufgabe kann nicht gespeichert werden</translation>
    </message>
    <message>
        <source>Cannot save %1:
%2</source>
        <translation>%1 kann nicht gespeichert werden:
%2</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Export view image</source>
        <translation>Ansicht als Bild exportieren</translation>
    </message>
    <message>
        <source>Images (*.png *.jpg)</source>
        <translation>Bilder (*.png *.jpg)</translation>
    </message>
    <message>
        <source>Cannot export the view</source>
        <translation>Die Ansicht kann nicht exportiert werden</translation>
    </message>
    <message>
        <source>Cannot write %1.</source>
        <translation>%1 kann nicht geschrieben werden.</translation>
    </message>
    <message>
        <source>Saved the view to %1</source>
        <translation>Ansicht in %1 gespeichert</translation>
    </message>
    <message>
        <source>Hand profile needed</source>
        <translation>Handprofil nötig</translation>
    </message>
    <message>
        <source>%1 is a URDF without a hand profile beside it. A hand profile names the fingers, their tip links and fingertip spheres; write one next to the URDF (see docs/hand-profile.md) and drop that instead.</source>
        <translation>%1 ist eine URDF ohne Handprofil daneben. Ein Handprofil nennt die Finger, ihre Spitzenglieder und Fingerspitzenkugeln; legen Sie eines neben die URDF (siehe docs/hand-profile.md) und ziehen Sie stattdessen dieses auf das Fenster.</translation>
    </message>
    <message>
        <source>Cannot use the mesh</source>
        <translation>Das Netz kann nicht verwendet werden</translation>
    </message>
    <message>
        <source>Object: %1</source>
        <translation>Objekt: %1</translation>
    </message>
    <message>
        <source>Unknown file</source>
        <translation>Unbekannte Datei</translation>
    </message>
    <message>
        <source>%1 is neither a task, a hand profile, a URDF nor a mesh.</source>
        <translation>%1 ist weder eine Aufgabe noch ein Handprofil, eine URDF oder ein Netz.</translation>
    </message>
    <message>
        <source>Cannot use the hand</source>
        <translation>Die Hand kann nicht verwendet werden</translation>
    </message>
    <message>
        <source>Hand: %1</source>
        <translation>Hand: %1</translation>
    </message>
    <message>
        <source>Candidate %1 (grasp %2) at via point %3 of %4</source>
        <translation>Kandidat %1 (Griff %2) am Zwischenpunkt %3 von %4</translation>
    </message>
    <message>
        <source>: rejected (%1)</source>
        <translation>: verworfen (%1)</translation>
    </message>
    <message>
        <source>Click on the object to place the contact, or press Esc</source>
        <translation>Auf das Objekt klicken, um den Kontakt zu setzen, oder Esc drücken</translation>
    </message>
    <message>
        <source>x %1, y %2 mm</source>
        <translation>x %1, y %2 mm</translation>
    </message>
    <message>
        <source>x %1, y %2, z %3 mm</source>
        <translation>x %1, y %2, z %3 mm</translation>
    </message>
    <message>
        <source>Added waypoint %1</source>
        <translation>Wegpunkt %1 hinzugefügt</translation>
    </message>
    <message>
        <source>Click on the object to place the contact of %1 (Esc cancels)</source>
        <translation>Auf das Objekt klicken, um den Kontakt von %1 zu setzen (Esc bricht ab)</translation>
    </message>
    <message>
        <source>Placed the contact of %1 at (%2, %3, %4) mm</source>
        <translation>Kontakt von %1 bei (%2, %3, %4) mm gesetzt</translation>
    </message>
    <message>
        <source>Building the workspace maps…</source>
        <translation>Die Arbeitsraumkarten werden erstellt…</translation>
    </message>
    <message>
        <source>Workspace shown</source>
        <translation>Arbeitsraum angezeigt</translation>
    </message>
    <message>
        <source>Cannot plan</source>
        <translation>Planung nicht möglich</translation>
    </message>
    <message>
        <source>Planning…</source>
        <translation>Planung läuft…</translation>
    </message>
    <message>
        <source>Contact placement cancelled</source>
        <translation>Setzen des Kontakts abgebrochen</translation>
    </message>
    <message>
        <source>Planning stopped: partial result, </source>
        <translation>Planung angehalten: Teilergebnis, </translation>
    </message>
    <message>
        <source>Planned: </source>
        <translation>Geplant: </translation>
    </message>
    <message>
        <source>%1 of %2 start poses have a valid grasp (%3 s)</source>
        <translation>%1 von %2 Startposen haben einen gültigen Griff (%3 s)</translation>
    </message>
    <message>
        <source>About Dexplan</source>
        <translation>Über Dexplan</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Dexplan %1&lt;/h3&gt;&lt;p&gt;Plans in-hand manipulation for multi-fingered robot hands: which start pose and which grasp let the hand move an object along a desired motion against a load, ranked by joint limits, contact normals, grasp quality and joint torques.&lt;/p&gt;&lt;p&gt;After Hertkorn, Roa and Borst, &lt;i&gt;Planning In-hand Object Manipulation with Multifingered Hands Considering Task Constraints&lt;/i&gt;, ICRA 2013.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Dexplan %1&lt;/h3&gt;&lt;p&gt;Plant die Manipulation in der Hand für mehrfingrige Roboterhände: welche Startpose und welcher Griff die Hand ein Objekt gegen eine Last entlang einer gewünschten Bewegung führen lassen, bewertet nach Gelenkgrenzen, Kontaktnormalen, Griffqualität und Gelenkmomenten.&lt;/p&gt;&lt;p&gt;Nach Hertkorn, Roa und Borst, &lt;i&gt;Planning In-hand Object Manipulation with Multifingered Hands Considering Task Constraints&lt;/i&gt;, ICRA 2013.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>See-&amp;Through Object</source>
        <translation>&amp;Durchsichtiges Objekt</translation>
    </message>
    <message>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <source>Draw the object translucent; clicks reach waypoints and arrows inside it</source>
        <translation>Das Objekt durchscheinend zeichnen; Klicks erreichen Wegpunkte und Pfeile in seinem Inneren</translation>
    </message>
    <message>
        <source>Planning stopped</source>
        <translation>Planung angehalten</translation>
    </message>
</context>
<context>
    <name>dexplan::app::PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>System default</source>
        <translation>Systemvorgabe</translation>
    </message>
    <message>
        <source>Language:</source>
        <translation>Sprache:</translation>
    </message>
    <message>
        <source>all cores (%1)</source>
        <translation>alle Kerne (%1)</translation>
    </message>
    <message>
        <source>Threads the planner uses</source>
        <translation>Threads, die der Planer benutzt</translation>
    </message>
    <message>
        <source>Planner threads:</source>
        <translation>Threads des Planers:</translation>
    </message>
    <message>
        <source>The language changes when Dexplan is started next.</source>
        <translation>Die Sprache wechselt beim nächsten Start von Dexplan.</translation>
    </message>
</context>
<context>
    <name>dexplan::ui::CandidateTableModel</name>
    <message>
        <source>position (%1, %2, %3) m, rpy (%4, %5, %6)°</source>
        <translation>Position (%1, %2, %3) m, RPY (%4, %5, %6)°</translation>
    </message>
    <message>
        <source>valid</source>
        <translation>gültig</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>verworfen</translation>
    </message>
    <message>
        <source>Rank in the result (valid candidates first, by P)</source>
        <translation>Rang im Ergebnis (gültige Kandidaten zuerst, nach P)</translation>
    </message>
    <message>
        <source>Index of the start pose in the start poses table</source>
        <translation>Index der Startpose in der Tabelle der Startposen</translation>
    </message>
    <message>
        <source>P = Σ over via points of P_t (lower is better)</source>
        <translation>P = Σ über die Zwischenpunkte von P_t (niedriger ist besser)</translation>
    </message>
    <message>
        <source>Grasp quality Q_g: radius of the largest ball inside the grasp wrench space</source>
        <translation>Griffqualität Q_g: Radius der größten Kugel im Kraftwinderaum des Griffs</translation>
    </message>
    <message>
        <source>The first condition that rejected the candidate</source>
        <translation>Die erste Bedingung, die den Kandidaten verwarf</translation>
    </message>
    <message>
        <source>The via point where it was rejected (— before the motion)</source>
        <translation>Der Zwischenpunkt, an dem er verworfen wurde (— vor der Bewegung)</translation>
    </message>
    <message>
        <source>Rank</source>
        <translation>Rang</translation>
    </message>
    <message>
        <source>Start pose</source>
        <translation>Startpose</translation>
    </message>
    <message>
        <source>Grasp</source>
        <translation>Griff</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>P</source>
        <translation>P</translation>
    </message>
    <message>
        <source>w_q·P_q</source>
        <translation>w_q·P_q</translation>
    </message>
    <message>
        <source>w_a·P_a</source>
        <translation>w_a·P_a</translation>
    </message>
    <message>
        <source>w_fc·P_fc</source>
        <translation>w_fc·P_fc</translation>
    </message>
    <message>
        <source>w_τ·P_τ</source>
        <translation>w_τ·P_τ</translation>
    </message>
    <message>
        <source>Q_g</source>
        <translation>Q_g</translation>
    </message>
    <message>
        <source>Rejection</source>
        <translation>Verwerfung</translation>
    </message>
    <message>
        <source>At via</source>
        <translation>Am Zwischenpunkt</translation>
    </message>
    <message>
        <source>Detail</source>
        <translation>Einzelheiten</translation>
    </message>
</context>
<context>
    <name>dexplan::ui::HeatMapWidget</name>
    <message>
        <source>Axes:</source>
        <translation>Achsen:</translation>
    </message>
    <message>
        <source>x–y</source>
        <translation>x–y</translation>
    </message>
    <message>
        <source>x–z</source>
        <translation>x–z</translation>
    </message>
    <message>
        <source>y–z</source>
        <translation>y–z</translation>
    </message>
    <message>
        <source>The two axes of the hand frame H shown</source>
        <translation>Die zwei gezeigten Achsen des Handrahmens H</translation>
    </message>
    <message>
        <source>Slice:</source>
        <translation>Schnitt:</translation>
    </message>
    <message>
        <source>The value of the third axis shown</source>
        <translation>Der gezeigte Wert der dritten Achse</translation>
    </message>
    <message>
        <source>Orientation:</source>
        <translation>Orientierung:</translation>
    </message>
    <message>
        <source>One sampled orientation, or the best P over all of them</source>
        <translation>Eine abgetastete Orientierung oder das beste P über alle</translation>
    </message>
    <message>
        <source>%1 = %2 m</source>
        <translation>%1 = %2 m</translation>
    </message>
    <message>
        <source>best over orientations</source>
        <translation>bestes über die Orientierungen</translation>
    </message>
    <message>
        <source>θ = %1°</source>
        <translation>θ = %1°</translation>
    </message>
    <message>
        <source>roll %1°, pitch %2°, yaw %3°</source>
        <translation>Rollen %1°, Nicken %2°, Gieren %3°</translation>
    </message>
    <message>
        <source>no valid grasp</source>
        <translation>kein gültiger Griff</translation>
    </message>
    <message>
        <source>%1 = %2 m, %3 = %4 m</source>
        <translation>%1 = %2 m, %3 = %4 m</translation>
    </message>
    <message>
        <source>P = %1</source>
        <translation>P = %1</translation>
    </message>
    <message>
        <source>grasp %1</source>
        <translation>Griff %1</translation>
    </message>
    <message>
        <source>no valid grasp (reached %1)</source>
        <translation>kein gültiger Griff (erreicht: %1)</translation>
    </message>
    <message>
        <source>orientation: roll %1°, pitch %2°, yaw %3°</source>
        <translation>Orientierung: Rollen %1°, Nicken %2°, Gieren %3°</translation>
    </message>
    <message>
        <source>start pose #%1</source>
        <translation>Startpose #%1</translation>
    </message>
    <message>
        <source>No start poses to show</source>
        <translation>Keine Startposen zum Anzeigen</translation>
    </message>
    <message>
        <source>Best P per start position</source>
        <translation>Bestes P je Startposition</translation>
    </message>
    <message>
        <source>○ lowest in view: P = %1 at %2 = %3 m, %4 = %5 m</source>
        <translation>○ niedrigstes im Bild: P = %1 bei %2 = %3 m, %4 = %5 m</translation>
    </message>
    <message>
        <source>no valid grasp in view</source>
        <translation>kein gültiger Griff im Bild</translation>
    </message>
    <message>
        <source>%1 (m)</source>
        <translation>%1 (m)</translation>
    </message>
    <message>
        <source>P (lower is better)</source>
        <translation>P (niedriger ist besser)</translation>
    </message>
</context>
<context>
    <name>dexplan::ui::LoadEditor</name>
    <message>
        <source>Force at the CM (N):</source>
        <translation>Kraft im Schwerpunkt (N):</translation>
    </message>
    <message>
        <source>Torque (N·m):</source>
        <translation>Moment (N·m):</translation>
    </message>
    <message>
        <source>External force on the object along %1 in the hand frame</source>
        <translation>Äußere Kraft auf das Objekt entlang %1 im Handrahmen</translation>
    </message>
    <message>
        <source>External torque about %1 in the hand frame</source>
        <translation>Äußeres Moment um %1 im Handrahmen</translation>
    </message>
    <message>
        <source>Add the weight m·g</source>
        <translation>Gewicht m·g addieren</translation>
    </message>
    <message>
        <source>Add the object&apos;s weight to the force above</source>
        <translation>Das Gewicht des Objekts zur Kraft oben addieren</translation>
    </message>
    <message>
        <source>Weight from mass</source>
        <translation>Gewicht aus der Masse</translation>
    </message>
    <message>
        <source>Set the force to the object&apos;s weight m·g</source>
        <translation>Die Kraft auf das Gewicht m·g des Objekts setzen</translation>
    </message>
    <message>
        <source>Total force %1 N; the object&apos;s weight is %2 N (m = %3 kg).</source>
        <translation>Gesamtkraft %1 N; das Gewicht des Objekts ist %2 N (m = %3 kg).</translation>
    </message>
</context>
<context>
    <name>dexplan::ui::MotionEditor</name>
    <message>
        <source>Waypoints relative to the start pose. Drag them in the view; Ctrl+click adds one.</source>
        <translation>Wegpunkte relativ zur Startpose. In der Ansicht ziehen; Strg+Klick fügt einen hinzu.</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>Hinzufügen</translation>
    </message>
    <message>
        <source>Append a waypoint continuing the path</source>
        <translation>Einen Wegpunkt anhängen, der den Pfad fortsetzt</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Delete the selected waypoint</source>
        <translation>Den ausgewählten Wegpunkt löschen</translation>
    </message>
    <message>
        <source>Via points:</source>
        <translation>Zwischenpunkte:</translation>
    </message>
    <message>
        <source>Number of via points n_t along the motion, start and end included</source>
        <translation>Anzahl n_t der Zwischenpunkte entlang der Bewegung, Start und Ende eingeschlossen</translation>
    </message>
</context>
<context>
    <name>dexplan::ui::PenaltyChartWidget</name>
    <message>
        <source>Best valid candidates</source>
        <translation>Beste gültige Kandidaten</translation>
    </message>
    <message>
        <source>Via points of the selected candidate</source>
        <translation>Zwischenpunkte des ausgewählten Kandidaten</translation>
    </message>
    <message>
        <source>Show:</source>
        <translation>Zeigen:</translation>
    </message>
    <message>
        <source>How many of the best valid candidates to show</source>
        <translation>Wie viele der besten gültigen Kandidaten gezeigt werden</translation>
    </message>
    <message>
        <source>w_q·P_q</source>
        <translation>w_q·P_q</translation>
    </message>
    <message>
        <source>w_a·P_a</source>
        <translation>w_a·P_a</translation>
    </message>
    <message>
        <source>w_fc·P_fc</source>
        <translation>w_fc·P_fc</translation>
    </message>
    <message>
        <source>w_τ·P_τ</source>
        <translation>w_τ·P_τ</translation>
    </message>
    <message>
        <source>No result</source>
        <translation>Kein Ergebnis</translation>
    </message>
    <message>
        <source>%1 @ #%2</source>
        <translation>%1 @ #%2</translation>
    </message>
    <message>
        <source>No valid candidate</source>
        <translation>Kein gültiger Kandidat</translation>
    </message>
    <message>
        <source>Penalty parts of the best valid candidates (%1 shown)</source>
        <translation>Strafanteile der besten gültigen Kandidaten (%1 gezeigt)</translation>
    </message>
    <message>
        <source>Select a candidate to see its via points</source>
        <translation>Einen Kandidaten auswählen, um seine Zwischenpunkte zu sehen</translation>
    </message>
    <message>
        <source>Candidate %1 has no via point details</source>
        <translation>Kandidat %1 hat keine Einzelheiten zu den Zwischenpunkten</translation>
    </message>
    <message>
        <source>Penalty parts per via point of %1 (P = %2)</source>
        <translation>Strafanteile je Zwischenpunkt von %1 (P = %2)</translation>
    </message>
    <message>
        <source>Candidate</source>
        <translation>Kandidat</translation>
    </message>
    <message>
        <source>Via point</source>
        <translation>Zwischenpunkt</translation>
    </message>
    <message>
        <source>P</source>
        <translation>P</translation>
    </message>
    <message>
        <source>P_t</source>
        <translation>P_t</translation>
    </message>
    <message>
        <source>%1
%2 = %3
total %4</source>
        <translation>%1
%2 = %3
gesamt %4</translation>
    </message>
</context>
<context>
    <name>dexplan::ui::PlanningJob</name>
    <message>
        <source>Loading the hand and the object</source>
        <translation>Hand und Objekt werden geladen</translation>
    </message>
    <message>
        <source>Building the workspace maps</source>
        <translation>Die Arbeitsraumkarten werden erstellt</translation>
    </message>
    <message>
        <source>Planning</source>
        <translation>Planung</translation>
    </message>
    <message>
        <source>Planning (reference evaluator)</source>
        <translation>Planung (Referenzauswertung)</translation>
    </message>
    <message>
        <source>Internal error: %1</source>
        <translation>Interner Fehler: %1</translation>
    </message>
</context>
<context>
    <name>dexplan::ui::ResultText</name>
    <message>
        <source>palm collision</source>
        <translation>Kollision mit der Handfläche</translation>
    </message>
    <message>
        <source>contact unreachable</source>
        <translation>Kontakt nicht erreichbar</translation>
    </message>
    <message>
        <source>normal outside the fingertip&apos;s usable angle</source>
        <translation>Normale außerhalb des nutzbaren Winkels der Fingerspitze</translation>
    </message>
    <message>
        <source>finger collides with the object</source>
        <translation>Finger kollidiert mit dem Objekt</translation>
    </message>
    <message>
        <source>fingers collide with each other</source>
        <translation>Finger kollidieren miteinander</translation>
    </message>
    <message>
        <source>not force closure</source>
        <translation>nicht kraftschlüssig</translation>
    </message>
    <message>
        <source>no balancing contact forces</source>
        <translation>keine ausgleichenden Kontaktkräfte</translation>
    </message>
    <message>
        <source>joint torque above its limit</source>
        <translation>Gelenkmoment über seiner Grenze</translation>
    </message>
    <message>
        <source>not evaluated (stopped)</source>
        <translation>nicht ausgewertet (angehalten)</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>unbekannt</translation>
    </message>
    <message>
        <source>X: sampled only</source>
        <translation>X: nur abgetastet</translation>
    </message>
    <message>
        <source>X_reach: the fingers reach the object</source>
        <translation>X_reach: die Finger erreichen das Objekt</translation>
    </message>
    <message>
        <source>X_feas: the fingers have feasible contacts</source>
        <translation>X_feas: die Finger haben zulässige Kontakte</translation>
    </message>
    <message>
        <source>X_final: a valid grasp exists</source>
        <translation>X_final: ein gültiger Griff existiert</translation>
    </message>
    <message>
        <source>w_q·P_q (joint limits)</source>
        <translation>w_q·P_q (Gelenkgrenzen)</translation>
    </message>
    <message>
        <source>w_a·P_a (normal direction)</source>
        <translation>w_a·P_a (Normalenrichtung)</translation>
    </message>
    <message>
        <source>w_fc·P_fc (grasp quality)</source>
        <translation>w_fc·P_fc (Griffqualität)</translation>
    </message>
    <message>
        <source>w_τ·P_τ (joint torques)</source>
        <translation>w_τ·P_τ (Gelenkmomente)</translation>
    </message>
</context>
<context>
    <name>dexplan::ui::ResultsPanel</name>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>%1 kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>Cannot write the image %1: %2</source>
        <translation>Das Bild %1 kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>Start poses</source>
        <translation>Startposen</translation>
    </message>
    <message>
        <source>Show:</source>
        <translation>Zeigen:</translation>
    </message>
    <message>
        <source>All candidates</source>
        <translation>Alle Kandidaten</translation>
    </message>
    <message>
        <source>Valid candidates only</source>
        <translation>Nur gültige Kandidaten</translation>
    </message>
    <message>
        <source>Only the selected start pose</source>
        <translation>Nur die ausgewählte Startpose</translation>
    </message>
    <message>
        <source>Candidates</source>
        <translation>Kandidaten</translation>
    </message>
    <message>
        <source>Via points</source>
        <translation>Zwischenpunkte</translation>
    </message>
    <message>
        <source>Heat map</source>
        <translation>Wärmebild</translation>
    </message>
    <message>
        <source>Penalty chart</source>
        <translation>Strafdiagramm</translation>
    </message>
    <message>
        <source>Save result…</source>
        <translation>Ergebnis speichern…</translation>
    </message>
    <message>
        <source>Save the whole result as a JSON result file</source>
        <translation>Das ganze Ergebnis als JSON-Ergebnisdatei speichern</translation>
    </message>
    <message>
        <source>Export start poses…</source>
        <translation>Startposen exportieren…</translation>
    </message>
    <message>
        <source>Export the start pose table as CSV</source>
        <translation>Die Tabelle der Startposen als CSV exportieren</translation>
    </message>
    <message>
        <source>Export heat map…</source>
        <translation>Wärmebild exportieren…</translation>
    </message>
    <message>
        <source>Export the heat map as it is shown, as a PNG image</source>
        <translation>Das Wärmebild wie gezeigt als PNG-Bild exportieren</translation>
    </message>
    <message>
        <source>Export chart…</source>
        <translation>Diagramm exportieren…</translation>
    </message>
    <message>
        <source>Export the penalty chart as it is shown, as a PNG image</source>
        <translation>Das Strafdiagramm wie gezeigt als PNG-Bild exportieren</translation>
    </message>
    <message>
        <source>Warnings:</source>
        <translation>Warnungen:</translation>
    </message>
    <message>
        <source>No result yet: plan a task, or open a result file.</source>
        <translation>Noch kein Ergebnis: eine Aufgabe planen oder eine Ergebnisdatei öffnen.</translation>
    </message>
    <message>
        <source>Problem %1</source>
        <translation>Problem %1</translation>
    </message>
    <message>
        <source>%1 of %2 start poses valid</source>
        <translation>%1 von %2 Startposen gültig</translation>
    </message>
    <message>
        <source>%1 of %2 reported candidates valid</source>
        <translation>%1 von %2 gemeldeten Kandidaten gültig</translation>
    </message>
    <message>
        <source>max Q = %1</source>
        <translation>max Q = %1</translation>
    </message>
    <message>
        <source>best P = %1 at start pose #%2</source>
        <translation>bestes P = %1 bei Startpose #%2</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>partial: the run was stopped after %1 of %2 start poses</source>
        <translation>unvollständig: der Lauf wurde nach %1 von %2 Startposen angehalten</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Rejections (of %1 evaluated): %2</source>
        <translation>Verwerfungen (von %1 ausgewerteten): %2</translation>
    </message>
    <message numerus="yes">
        <source>%n warning(s), see the tooltip</source>
        <translation>
            <numerusform>%n Warnung, siehe Tooltip</numerusform>
            <numerusform>%n Warnungen, siehe Tooltip</numerusform>
        </translation>
    </message>
    <message>
        <source>Select a candidate to see its via points.</source>
        <translation>Einen Kandidaten auswählen, um seine Zwischenpunkte zu sehen.</translation>
    </message>
    <message>
        <source>Grasp %1 from start pose #%2</source>
        <translation>Griff %1 ab Startpose #%2</translation>
    </message>
    <message>
        <source>: valid, P = %1</source>
        <translation>: gültig, P = %1</translation>
    </message>
    <message>
        <source>: rejected (%1)</source>
        <translation>: verworfen (%1)</translation>
    </message>
    <message>
        <source>no via point details were kept for this candidate</source>
        <translation>für diesen Kandidaten wurden keine Einzelheiten zu den Zwischenpunkten behalten</translation>
    </message>
    <message>
        <source>There is no result to save.</source>
        <translation>Es gibt kein Ergebnis zum Speichern.</translation>
    </message>
    <message>
        <source>There is no result to export.</source>
        <translation>Es gibt kein Ergebnis zum Exportieren.</translation>
    </message>
    <message>
        <source>Save result</source>
        <translation>Ergebnis speichern</translation>
    </message>
    <message>
        <source>Result files (*.json)</source>
        <translation>Ergebnisdateien (*.json)</translation>
    </message>
    <message>
        <source>Export start poses</source>
        <translation>Startposen exportieren</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
    <message>
        <source>Export heat map</source>
        <translation>Wärmebild exportieren</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG-Bilder (*.png)</translation>
    </message>
    <message>
        <source>Export chart</source>
        <translation>Diagramm exportieren</translation>
    </message>
</context>
<context>
    <name>dexplan::ui::StartPoseTableModel</name>
    <message>
        <source>The run stopped before this pose</source>
        <translation>Der Lauf hielt vor dieser Pose an</translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation>%1 von %2</translation>
    </message>
    <message>
        <source>not evaluated (stopped)</source>
        <translation>nicht ausgewertet (angehalten)</translation>
    </message>
    <message>
        <source> at via point %1</source>
        <translation> am Zwischenpunkt %1</translation>
    </message>
    <message>
        <source>Object position in the hand frame H (m)</source>
        <translation>Objektposition im Handrahmen H (m)</translation>
    </message>
    <message>
        <source>Object orientation, fixed axes x, y, z (degrees)</source>
        <translation>Objektorientierung, feste Achsen x, y, z (Grad)</translation>
    </message>
    <message>
        <source>The most the pose reached: X ⊇ X_reach ⊇ X_feas ⊇ X_final</source>
        <translation>Das Meiste, das die Pose erreichte: X ⊇ X_reach ⊇ X_feas ⊇ X_final</translation>
    </message>
    <message>
        <source>Lowest penalty P over the valid grasps (lower is better)</source>
        <translation>Niedrigste Strafe P über die gültigen Griffe (niedriger ist besser)</translation>
    </message>
    <message>
        <source>Valid grasps of those evaluated</source>
        <translation>Gültige Griffe unter den ausgewerteten</translation>
    </message>
    <message>
        <source>Without a valid grasp: why the grasp that got furthest failed</source>
        <translation>Ohne gültigen Griff: warum der Griff scheiterte, der am weitesten kam</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>x (m)</source>
        <translation>x (m)</translation>
    </message>
    <message>
        <source>y (m)</source>
        <translation>y (m)</translation>
    </message>
    <message>
        <source>z (m)</source>
        <translation>z (m)</translation>
    </message>
    <message>
        <source>roll (°)</source>
        <translation>Rollen (°)</translation>
    </message>
    <message>
        <source>pitch (°)</source>
        <translation>Nicken (°)</translation>
    </message>
    <message>
        <source>θ (°)</source>
        <translation>θ (°)</translation>
    </message>
    <message>
        <source>yaw (°)</source>
        <translation>Gieren (°)</translation>
    </message>
    <message>
        <source>Set</source>
        <translation>Menge</translation>
    </message>
    <message>
        <source>Best P</source>
        <translation>Bestes P</translation>
    </message>
    <message>
        <source>Best grasp</source>
        <translation>Bester Griff</translation>
    </message>
    <message>
        <source>Valid grasps</source>
        <translation>Gültige Griffe</translation>
    </message>
    <message>
        <source>Why none</source>
        <translation>Warum keiner</translation>
    </message>
</context>
<context>
    <name>dexplan::ui::TaskCommands</name>
    <message>
        <source>Add waypoint</source>
        <translation>Wegpunkt hinzufügen</translation>
    </message>
    <message>
        <source>Delete waypoint</source>
        <translation>Wegpunkt löschen</translation>
    </message>
    <message>
        <source>Move waypoint</source>
        <translation>Wegpunkt verschieben</translation>
    </message>
    <message>
        <source>Change via points</source>
        <translation>Zwischenpunkte ändern</translation>
    </message>
    <message>
        <source>Change external load</source>
        <translation>Äußere Last ändern</translation>
    </message>
    <message>
        <source>Change problem</source>
        <translation>Problem ändern</translation>
    </message>
    <message>
        <source>Change used fingers</source>
        <translation>Benutzte Finger ändern</translation>
    </message>
    <message>
        <source>Change friction</source>
        <translation>Reibung ändern</translation>
    </message>
    <message>
        <source>Change force model</source>
        <translation>Kraftmodell ändern</translation>
    </message>
    <message>
        <source>Change penalty parameters</source>
        <translation>Strafparameter ändern</translation>
    </message>
    <message>
        <source>Change planner settings</source>
        <translation>Planereinstellungen ändern</translation>
    </message>
    <message>
        <source>Change start region</source>
        <translation>Startbereich ändern</translation>
    </message>
    <message>
        <source>Add start pose</source>
        <translation>Startpose hinzufügen</translation>
    </message>
    <message>
        <source>Delete start pose</source>
        <translation>Startpose löschen</translation>
    </message>
    <message>
        <source>Change start pose</source>
        <translation>Startpose ändern</translation>
    </message>
    <message>
        <source>Add grasp</source>
        <translation>Griff hinzufügen</translation>
    </message>
    <message>
        <source>Delete grasp</source>
        <translation>Griff löschen</translation>
    </message>
    <message>
        <source>Change grasp</source>
        <translation>Griff ändern</translation>
    </message>
    <message>
        <source>Change grasp enumeration</source>
        <translation>Griffaufzählung ändern</translation>
    </message>
    <message>
        <source>Rename task</source>
        <translation>Aufgabe umbenennen</translation>
    </message>
    <message>
        <source>Change object</source>
        <translation>Objekt ändern</translation>
    </message>
    <message>
        <source>Change hand</source>
        <translation>Hand ändern</translation>
    </message>
</context>
<context>
    <name>dexplan::ui::TaskDocument</name>
    <message>
        <source>No hand profile is set.</source>
        <translation>Es ist kein Handprofil gesetzt.</translation>
    </message>
</context>
<context>
    <name>dexplan::ui::TaskPanel</name>
    <message>
        <source>General</source>
        <translation>Allgemein</translation>
    </message>
    <message>
        <source>What the task is about</source>
        <translation>Worum es in der Aufgabe geht</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>Name:</translation>
    </message>
    <message>
        <source>Description:</source>
        <translation>Beschreibung:</translation>
    </message>
    <message>
        <source>Hand</source>
        <translation>Hand</translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation>Wählen…</translation>
    </message>
    <message>
        <source>Choose a hand profile (*.profile.json) or drop one on the window</source>
        <translation>Ein Handprofil (*.profile.json) wählen oder auf das Fenster ziehen</translation>
    </message>
    <message>
        <source>Used fingers:</source>
        <translation>Benutzte Finger:</translation>
    </message>
    <message>
        <source>Object</source>
        <translation>Objekt</translation>
    </message>
    <message>
        <source>Mesh</source>
        <translation>Netz</translation>
    </message>
    <message>
        <source>Box</source>
        <translation>Quader</translation>
    </message>
    <message>
        <source>Rectangle (planar)</source>
        <translation>Rechteck (eben)</translation>
    </message>
    <message>
        <source>Sphere</source>
        <translation>Kugel</translation>
    </message>
    <message>
        <source>Cylinder</source>
        <translation>Zylinder</translation>
    </message>
    <message>
        <source>Shape:</source>
        <translation>Form:</translation>
    </message>
    <message>
        <source>Choose a mesh (STL, OBJ, PLY, DAE) or drop one on the window</source>
        <translation>Ein Netz (STL, OBJ, PLY, DAE) wählen oder auf das Fenster ziehen</translation>
    </message>
    <message>
        <source>Mesh:</source>
        <translation>Netz:</translation>
    </message>
    <message>
        <source>Full extent along %1 in mm</source>
        <translation>Volle Ausdehnung entlang %1 in mm</translation>
    </message>
    <message>
        <source>Size (mm):</source>
        <translation>Größe (mm):</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Radius:</source>
        <translation>Radius:</translation>
    </message>
    <message>
        <source>Length:</source>
        <translation>Länge:</translation>
    </message>
    <message>
        <source> kg</source>
        <translation> kg</translation>
    </message>
    <message>
        <source>from volume</source>
        <translation>aus dem Volumen</translation>
    </message>
    <message>
        <source>Mass in kg; 0 takes it from the volume and the density</source>
        <translation>Masse in kg; 0 nimmt sie aus Volumen und Dichte</translation>
    </message>
    <message>
        <source>Mass:</source>
        <translation>Masse:</translation>
    </message>
    <message>
        <source>Spacing of the point shell&apos;s samples</source>
        <translation>Abstand der Abtastpunkte der Punkthülle</translation>
    </message>
    <message>
        <source>Shell spacing:</source>
        <translation>Punktabstand der Hülle:</translation>
    </message>
    <message>
        <source>Problem</source>
        <translation>Problem</translation>
    </message>
    <message>
        <source>1: fixed start pose, rank the grasps</source>
        <translation>1: feste Startpose, Griffe bewerten</translation>
    </message>
    <message>
        <source>2: fixed grasp, search the start poses</source>
        <translation>2: fester Griff, Startposen suchen</translation>
    </message>
    <message>
        <source>3: search start poses and grasps</source>
        <translation>3: Startposen und Griffe suchen</translation>
    </message>
    <message>
        <source>Which of the three planning problems to solve</source>
        <translation>Welches der drei Planungsprobleme gelöst wird</translation>
    </message>
    <message>
        <source>Contact and penalties</source>
        <translation>Kontakt und Strafen</translation>
    </message>
    <message>
        <source>Friction coefficient μ; the friction cone&apos;s half-angle is atan μ</source>
        <translation>Reibungskoeffizient μ; der halbe Öffnungswinkel des Reibkegels ist atan μ</translation>
    </message>
    <message>
        <source>Friction μ:</source>
        <translation>Reibung μ:</translation>
    </message>
    <message>
        <source>Edges s of the linearised friction cone (spatial tasks)</source>
        <translation>Kanten s des linearisierten Reibkegels (räumliche Aufgaben)</translation>
    </message>
    <message>
        <source>Cone edges:</source>
        <translation>Kegelkanten:</translation>
    </message>
    <message>
        <source>Minimum norm (paper)</source>
        <translation>Minimale Norm (wie im Artikel)</translation>
    </message>
    <message>
        <source>Inside the friction cones</source>
        <translation>Innerhalb der Reibkegel</translation>
    </message>
    <message>
        <source>How contact forces balancing the load are found</source>
        <translation>Wie die Kontaktkräfte gefunden werden, die die Last ausgleichen</translation>
    </message>
    <message>
        <source>Contact forces:</source>
        <translation>Kontaktkräfte:</translation>
    </message>
    <message>
        <source>λ_q, the steepness of the joint limit penalty</source>
        <translation>λ_q, die Steilheit der Strafe für Gelenkgrenzen</translation>
    </message>
    <message>
        <source>λ joint limits:</source>
        <translation>λ Gelenkgrenzen:</translation>
    </message>
    <message>
        <source>λ_a, the steepness of the normal direction penalty</source>
        <translation>λ_a, die Steilheit der Strafe für die Normalenrichtung</translation>
    </message>
    <message>
        <source>λ normal direction:</source>
        <translation>λ Normalenrichtung:</translation>
    </message>
    <message>
        <source>automatic</source>
        <translation>automatisch</translation>
    </message>
    <message>
        <source>ρ = the largest distance from the CM to the point shell</source>
        <translation>ρ = der größte Abstand vom Schwerpunkt zur Punkthülle</translation>
    </message>
    <message>
        <source>Torque scale ρ:</source>
        <translation>Momentenmaßstab ρ:</translation>
    </message>
    <message>
        <source>Start poses</source>
        <translation>Startposen</translation>
    </message>
    <message>
        <source>The object&apos;s poses at the start of the motion (centre of mass in mm, orientation in degrees).</source>
        <translation>Die Posen des Objekts zu Beginn der Bewegung (Schwerpunkt in mm, Orientierung in Grad).</translation>
    </message>
    <message>
        <source>x (mm)</source>
        <translation>x (mm)</translation>
    </message>
    <message>
        <source>y (mm)</source>
        <translation>y (mm)</translation>
    </message>
    <message>
        <source>z (mm)</source>
        <translation>z (mm)</translation>
    </message>
    <message>
        <source>Roll (°)</source>
        <translation>Rollen (°)</translation>
    </message>
    <message>
        <source>Pitch (°)</source>
        <translation>Nicken (°)</translation>
    </message>
    <message>
        <source>Yaw (°)</source>
        <translation>Gieren (°)</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>Hinzufügen</translation>
    </message>
    <message>
        <source>Add a start pose (a copy of the selected one)</source>
        <translation>Eine Startpose hinzufügen (eine Kopie der ausgewählten)</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Delete the selected start pose</source>
        <translation>Die ausgewählte Startpose löschen</translation>
    </message>
    <message>
        <source>Start region</source>
        <translation>Startbereich</translation>
    </message>
    <message>
        <source>Automatic (the fingers&apos; workspace, grown by the object)</source>
        <translation>Automatisch (Arbeitsraum der Finger, um das Objekt vergrößert)</translation>
    </message>
    <message>
        <source>Min (mm)</source>
        <translation>Min (mm)</translation>
    </message>
    <message>
        <source>Max (mm)</source>
        <translation>Max (mm)</translation>
    </message>
    <message>
        <source>Step (mm)</source>
        <translation>Schritt (mm)</translation>
    </message>
    <message>
        <source>Roll</source>
        <translation>Rollen</translation>
    </message>
    <message>
        <source>Pitch</source>
        <translation>Nicken</translation>
    </message>
    <message>
        <source>Yaw</source>
        <translation>Gieren</translation>
    </message>
    <message>
        <source>Min (°)</source>
        <translation>Min (°)</translation>
    </message>
    <message>
        <source>Max (°)</source>
        <translation>Max (°)</translation>
    </message>
    <message>
        <source>Step (°)</source>
        <translation>Schritt (°)</translation>
    </message>
    <message>
        <source>Base (°)</source>
        <translation>Basis (°)</translation>
    </message>
    <message>
        <source>0: one orientation</source>
        <translation>0: eine Orientierung</translation>
    </message>
    <message>
        <source>Grasps</source>
        <translation>Griffe</translation>
    </message>
    <message>
        <source>Enumerate from the point shell</source>
        <translation>Aus der Punkthülle aufzählen</translation>
    </message>
    <message>
        <source>Try every combination of feasible shell points instead of the given grasps</source>
        <translation>Jede Kombination zulässiger Hüllpunkte statt der gegebenen Griffe versuchen</translation>
    </message>
    <message>
        <source>every </source>
        <translation>jeder </translation>
    </message>
    <message>
        <source>Use every k-th feasible point per finger</source>
        <translation>Jeden k-ten zulässigen Punkt je Finger verwenden</translation>
    </message>
    <message>
        <source>Add a grasp; then pick its contacts on the object</source>
        <translation>Einen Griff hinzufügen; dann seine Kontakte auf dem Objekt wählen</translation>
    </message>
    <message>
        <source>Delete the selected grasp</source>
        <translation>Den ausgewählten Griff löschen</translation>
    </message>
    <message>
        <source>Contacts of the selected grasp (in the object frame, mm). Pick places one by clicking on the object.</source>
        <translation>Kontakte des ausgewählten Griffs (im Objektrahmen, mm). Wählen setzt einen durch einen Klick auf das Objekt.</translation>
    </message>
    <message>
        <source>Finger</source>
        <translation>Finger</translation>
    </message>
    <message>
        <source>Point (mm)</source>
        <translation>Punkt (mm)</translation>
    </message>
    <message>
        <source>Planner</source>
        <translation>Planer</translation>
    </message>
    <message>
        <source>Voxel size of the reachability maps</source>
        <translation>Voxelgröße der Erreichbarkeitskarten</translation>
    </message>
    <message>
        <source>Map resolution:</source>
        <translation>Kartenauflösung:</translation>
    </message>
    <message>
        <source>Best candidates kept per start pose</source>
        <translation>Beste Kandidaten, die je Startpose behalten werden</translation>
    </message>
    <message>
        <source>Candidates kept:</source>
        <translation>Behaltene Kandidaten:</translation>
    </message>
    <message>
        <source>Distance below which hand and object count as colliding</source>
        <translation>Abstand, unter dem Hand und Objekt als kollidierend gelten</translation>
    </message>
    <message>
        <source>Collision tolerance:</source>
        <translation>Kollisionstoleranz:</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(keine)</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n finger(s), %2 joints, %3</source>
        <translation>
            <numerusform>%1: %n Finger, %2 Gelenke, %3</numerusform>
            <numerusform>%1: %n Finger, %2 Gelenke, %3</numerusform>
        </translation>
    </message>
    <message>
        <source>planar</source>
        <translation>eben</translation>
    </message>
    <message>
        <source>spatial</source>
        <translation>räumlich</translation>
    </message>
    <message numerus="yes">
        <source>%n joint(s), fingertip radius %1 mm</source>
        <translation>
            <numerusform>%n Gelenk, Fingerspitzenradius %1 mm</numerusform>
            <numerusform>%n Gelenke, Fingerspitzenradius %1 mm</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 × %2 × %3 mm, %4 kg, %n shell point(s)</source>
        <translation>
            <numerusform>%1 × %2 × %3 mm, %4 kg, %n Hüllpunkt</numerusform>
            <numerusform>%1 × %2 × %3 mm, %4 kg, %n Hüllpunkte</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n orientation(s) at each position of the automatic box</source>
        <translation>
            <numerusform>%n Orientierung an jeder Position des automatischen Quaders</numerusform>
            <numerusform>%n Orientierungen an jeder Position des automatischen Quaders</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 positions × %2 orientations = %3 start poses</source>
        <translation>%1 Positionen × %2 Orientierungen = %3 Startposen</translation>
    </message>
    <message numerus="yes">
        <source>%n contact(s); double-click to rename</source>
        <translation>
            <numerusform>%n Kontakt; Doppelklick zum Umbenennen</numerusform>
            <numerusform>%n Kontakte; Doppelklick zum Umbenennen</numerusform>
        </translation>
    </message>
    <message>
        <source>Inward normal (%1, %2, %3)</source>
        <translation>Nach innen zeigende Normale (%1, %2, %3)</translation>
    </message>
    <message>
        <source>not placed</source>
        <translation>nicht gesetzt</translation>
    </message>
    <message>
        <source>Pick</source>
        <translation>Wählen</translation>
    </message>
    <message>
        <source>Click on the object to place the contact of %1</source>
        <translation>Auf das Objekt klicken, um den Kontakt von %1 zu setzen</translation>
    </message>
    <message>
        <source>Choose a hand profile</source>
        <translation>Ein Handprofil wählen</translation>
    </message>
    <message>
        <source>Hand profiles (*.json);;All files (*)</source>
        <translation>Handprofile (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Hand profile</source>
        <translation>Handprofil</translation>
    </message>
    <message>
        <source>Cannot use this hand profile:
%1</source>
        <translation>Dieses Handprofil kann nicht verwendet werden:
%1</translation>
    </message>
    <message>
        <source>Choose an object mesh</source>
        <translation>Ein Objektnetz wählen</translation>
    </message>
    <message>
        <source>Meshes (*.stl *.obj *.ply *.dae *.off);;All files (*)</source>
        <translation>Netze (*.stl *.obj *.ply *.dae *.off);;Alle Dateien (*)</translation>
    </message>
</context>
<context>
    <name>dexplan::ui::ViaPointTableModel</name>
    <message>
        <source>|f| = %1 N</source>
        <translation>|f| = %1 N</translation>
    </message>
    <message>
        <source>β = %1°</source>
        <translation>β = %1°</translation>
    </message>
    <message>
        <source>finger %1</source>
        <translation>Finger %1</translation>
    </message>
    <message>
        <source>Joint angles of %1&apos;s actuated DOFs (degrees)</source>
        <translation>Gelenkwinkel der angetriebenen Freiheitsgrade von %1 (Grad)</translation>
    </message>
    <message>
        <source>Force %1 applies on the object, in H (N)</source>
        <translation>Kraft, die %1 auf das Objekt ausübt, in H (N)</translation>
    </message>
    <message>
        <source>Joint torques of %1 (N·m)</source>
        <translation>Gelenkmomente von %1 (N·m)</translation>
    </message>
    <message>
        <source>Largest |τ_j| / τ_max,j of %1 (above 1 is invalid)</source>
        <translation>Größtes |τ_j| / τ_max,j von %1 (über 1 ist ungültig)</translation>
    </message>
    <message>
        <source>%1 q (°)</source>
        <translation>%1 q (°)</translation>
    </message>
    <message>
        <source>%1 f (N)</source>
        <translation>%1 f (N)</translation>
    </message>
    <message>
        <source>%1 τ (N·m)</source>
        <translation>%1 τ (N·m)</translation>
    </message>
    <message>
        <source>%1 τ/τ_max</source>
        <translation>%1 τ/τ_max</translation>
    </message>
    <message>
        <source>Object position in the hand frame H (m)</source>
        <translation>Objektposition im Handrahmen H (m)</translation>
    </message>
    <message>
        <source>Object orientation, fixed axes x, y, z (degrees)</source>
        <translation>Objektorientierung, feste Achsen x, y, z (Grad)</translation>
    </message>
    <message>
        <source>P_t = w_q·P_q + w_a·P_a + w_fc·P_fc + w_τ·P_τ at this via point</source>
        <translation>P_t = w_q·P_q + w_a·P_a + w_fc·P_fc + w_τ·P_τ an diesem Zwischenpunkt</translation>
    </message>
    <message>
        <source>Via</source>
        <translation>Zw.</translation>
    </message>
    <message>
        <source>x (m)</source>
        <translation>x (m)</translation>
    </message>
    <message>
        <source>y (m)</source>
        <translation>y (m)</translation>
    </message>
    <message>
        <source>z (m)</source>
        <translation>z (m)</translation>
    </message>
    <message>
        <source>roll (°)</source>
        <translation>Rollen (°)</translation>
    </message>
    <message>
        <source>pitch (°)</source>
        <translation>Nicken (°)</translation>
    </message>
    <message>
        <source>θ (°)</source>
        <translation>θ (°)</translation>
    </message>
    <message>
        <source>yaw (°)</source>
        <translation>Gieren (°)</translation>
    </message>
    <message>
        <source>P_t</source>
        <translation>P_t</translation>
    </message>
    <message>
        <source>w_q·P_q</source>
        <translation>w_q·P_q</translation>
    </message>
    <message>
        <source>w_a·P_a</source>
        <translation>w_a·P_a</translation>
    </message>
    <message>
        <source>w_fc·P_fc</source>
        <translation>w_fc·P_fc</translation>
    </message>
    <message>
        <source>w_τ·P_τ</source>
        <translation>w_τ·P_τ</translation>
    </message>
</context>
<context>
    <name>dexplan::ui::WaypointTableModel</name>
    <message>
        <source>Δx (mm)</source>
        <translation>Δx (mm)</translation>
    </message>
    <message>
        <source>Δy (mm)</source>
        <translation>Δy (mm)</translation>
    </message>
    <message>
        <source>Δz (mm)</source>
        <translation>Δz (mm)</translation>
    </message>
    <message>
        <source>Roll (°)</source>
        <translation>Rollen (°)</translation>
    </message>
    <message>
        <source>Pitch (°)</source>
        <translation>Nicken (°)</translation>
    </message>
    <message>
        <source>Yaw (°)</source>
        <translation>Gieren (°)</translation>
    </message>
</context>
</TS>
