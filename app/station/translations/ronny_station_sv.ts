<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="sv_SE">
<context>
    <name>AboutDialog</name>
    <message>
        <source>Header</source>
        <translation>Huvudbyte</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Meddelande</translation>
    </message>
    <message>
        <source>From → to</source>
        <translation>Från → till</translation>
    </message>
    <message>
        <source>Bytes</source>
        <translation>Byte</translation>
    </message>
    <message>
        <source>Dialects</source>
        <translation>Dialekter</translation>
    </message>
    <message>
        <source>About Ronny Ground Station</source>
        <translation>Om Ronny markstation</translation>
    </message>
    <message>
        <source>Protocol table built into this program:</source>
        <translation>Protokolltabellen i detta program:</translation>
    </message>
    <message>
        <source>Ronny Ground Station %1
The ground station of the Ronny rescue robot.
Qt %2 (built with Qt %3)
Protocol table: %4 messages</source>
        <translation>Ronny markstation %1
Markstationen för räddningsroboten Ronny.
Qt %2 (byggd med Qt %3)
Protokolltabell: %4 meddelanden</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Stäng</translation>
    </message>
</context>
<context>
    <name>BringupDialog</name>
    <message>
        <source>&lt;b&gt;Bring-up&lt;/b&gt;&lt;p&gt;Each step shows what to do, what the robot reports and whether the step passed. Steps may be done in any order or skipped: a skipped step leaves the robot&apos;s value. The last page writes the results to the robot, reads them back and saves them as a calibration file beside the recordings.</source>
        <translation>&lt;b&gt;Idrifttagning&lt;/b&gt;&lt;p&gt;Varje steg visar vad som ska göras, vad roboten rapporterar och om steget godkändes. Stegen kan göras i valfri ordning eller hoppas över: ett överhoppat steg lämnar robotens värde. Sista sidan skriver resultaten till roboten, läser tillbaka dem och sparar dem som en kalibreringsfil bredvid inspelningarna.</translation>
    </message>
    <message>
        <source>stored</source>
        <translation>sparat</translation>
    </message>
    <message>
        <source>%1, running on the defaults</source>
        <translation>%1, kör på standardvärdena</translation>
    </message>
    <message>
        <source>Read the robot&apos;s calibration</source>
        <translation>Läs robotens kalibrering</translation>
    </message>
    <message>
        <source>Bring-up</source>
        <translation>Idrifttagning</translation>
    </message>
    <message>
        <source>The robot&apos;s calibration</source>
        <translation>Robotens kalibrering</translation>
    </message>
    <message>
        <source>Write and save</source>
        <translation>Skriv och spara</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Tillbaka</translation>
    </message>
    <message>
        <source>Next</source>
        <translation>Nästa</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Stäng</translation>
    </message>
    <message>
        <source>%1 of %2 fields...</source>
        <translation>%1 av %2 fält...</translation>
    </message>
    <message>
        <source>Reading...</source>
        <translation>Läser...</translation>
    </message>
    <message>
        <source>Nothing to write: no step has passed and no file is loaded.</source>
        <translation>Inget att skriva: inget steg har godkänts och ingen fil är inläst.</translation>
    </message>
    <message>
        <source>Not connected to a robot.</source>
        <translation>Inte ansluten till en robot.</translation>
    </message>
    <message>
        <source>Writing...</source>
        <translation>Skriver...</translation>
    </message>
    <message>
        <source>&lt;b&gt;Failed:&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;Misslyckades:&lt;/b&gt; %1</translation>
    </message>
    <message>
        <source>Read: the control unit&apos;s block is %1, the sensor unit&apos;s %2.</source>
        <translation>Läst: styrenhetens block är %1, sensorenhetens %2.</translation>
    </message>
    <message>
        <source>&lt;b&gt;The robot holds other values:&lt;/b&gt;&lt;br&gt;%1</source>
        <translation>&lt;b&gt;Roboten har andra värden:&lt;/b&gt;&lt;br&gt;%1</translation>
    </message>
    <message>
        <source>&lt;b&gt;Written and read back:&lt;/b&gt; the robot holds every value found.</source>
        <translation>&lt;b&gt;Skrivet och tillbakaläst:&lt;/b&gt; roboten har alla funna värden.</translation>
    </message>
    <message>
        <source>Enter a file name to save the calibration.</source>
        <translation>Ange ett filnamn för att spara kalibreringen.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Not saved:&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;Inte sparat:&lt;/b&gt; %1</translation>
    </message>
    <message>
        <source>Saved as %1.</source>
        <translation>Sparat som %1.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Not loaded:&lt;/b&gt;&lt;br&gt;%1</source>
        <translation>&lt;b&gt;Inte inläst:&lt;/b&gt;&lt;br&gt;%1</translation>
    </message>
    <message>
        <source>Loaded %1: write it to the robot with the button above.</source>
        <translation>Läste in %1: skriv den till roboten med knappen ovan.</translation>
    </message>
</context>
<context>
    <name>BringupStep</name>
    <message>
        <source>Since Start: %1 mm driven, %2 rotation units turned (%3 odometry reports)</source>
        <translation>Sedan Start: %1 mm körda, %2 rotationsenheter vridna (%3 odometrirapporter)</translation>
    </message>
    <message>
        <source>left rear</source>
        <translation>vänster bak</translation>
    </message>
    <message>
        <source>left front</source>
        <translation>vänster fram</translation>
    </message>
    <message>
        <source>right front</source>
        <translation>höger fram</translation>
    </message>
    <message>
        <source>right rear</source>
        <translation>höger bak</translation>
    </message>
    <message>
        <source>front</source>
        <translation>fram</translation>
    </message>
    <message>
        <source>No IR readings from the robot yet.</source>
        <translation>Inga IR-värden från roboten än.</translation>
    </message>
    <message>
        <source>far</source>
        <translation>långt</translation>
    </message>
    <message>
        <source>near</source>
        <translation>nära</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>&lt;b&gt;Passed:&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;Godkänt:&lt;/b&gt; %1</translation>
    </message>
    <message>
        <source>&lt;b&gt;Failed:&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;Misslyckades:&lt;/b&gt; %1</translation>
    </message>
    <message>
        <source>&lt;b&gt;Not sent:&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;Inte skickat:&lt;/b&gt; %1</translation>
    </message>
    <message>
        <source>the link does not take commands now.</source>
        <translation>länken tar inte emot kommandon nu.</translation>
    </message>
</context>
<context>
    <name>BringupWritePage</name>
    <message>
        <source>Write to the robot</source>
        <translation>Skriv till roboten</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Spara</translation>
    </message>
    <message>
        <source>Load</source>
        <translation>Läs in</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>Fält</translation>
    </message>
    <message>
        <source>On the robot</source>
        <translation>På roboten</translation>
    </message>
    <message>
        <source>Found</source>
        <translation>Funnet</translation>
    </message>
    <message>
        <source>Read back</source>
        <translation>Tillbakaläst</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Bläddra...</translation>
    </message>
    <message>
        <source>Calibration file</source>
        <translation>Kalibreringsfil</translation>
    </message>
    <message>
        <source>Load a file</source>
        <translation>Läs in en fil</translation>
    </message>
    <message>
        <source>The steps&apos; results are written to the robot field by field; each write is read back, and the whole calibration is read again and compared.</source>
        <translation>Stegens resultat skrivs till roboten fält för fält; varje skrivning läses tillbaka, och hela kalibreringen läses igen och jämförs.</translation>
    </message>
    <message>
        <source>Save the calibration</source>
        <translation>Spara kalibreringen</translation>
    </message>
    <message>
        <source>Calibration files (*.calibration)</source>
        <translation>Kalibreringsfiler (*.calibration)</translation>
    </message>
    <message>
        <source>Load a calibration</source>
        <translation>Läs in en kalibrering</translation>
    </message>
    <message>
        <source>Calibration files (*.calibration);;All files (*)</source>
        <translation>Kalibreringsfiler (*.calibration);;Alla filer (*)</translation>
    </message>
</context>
<context>
    <name>CalibrationExchange</name>
    <message>
        <source>the link closed</source>
        <translation>länken stängdes</translation>
    </message>
    <message>
        <source>the robot&apos;s link does not take commands now</source>
        <translation>robotens länk tar inte emot kommandon nu</translation>
    </message>
</context>
<context>
    <name>CoastStep</name>
    <message>
        <source>Coast and brake</source>
        <translation>Frirullning och broms</translation>
    </message>
    <message>
        <source>Run the coast test</source>
        <translation>Kör frirullningsprovet</translation>
    </message>
    <message>
        <source>Put the robot on the floor in manual mode with at least 1 m free ahead. Run the coast test: the station drives forward for one second and brakes; the odometry says how far the robot rolls after the stop.</source>
        <translation>Ställ roboten på golvet i manuellt läge med minst 1 m fritt framför. Kör frirullningsprovet: stationen kör framåt en sekund och bromsar; odometrin visar hur långt roboten rullar efter stoppet.</translation>
    </message>
    <message>
        <source>the robot did not drive before the stop</source>
        <translation>roboten körde inte före stoppet</translation>
    </message>
    <message>
        <source>Braking... (the link&apos;s round trip: %1 ms)</source>
        <translation>Bromsar... (länkens tur och retur: %1 ms)</translation>
    </message>
    <message>
        <source>Driving at %1 mm/s</source>
        <translation>Kör i %1 mm/s</translation>
    </message>
    <message>
        <source>the robot did not answer request_mission_phase: is the link to the control unit up?</source>
        <translation>roboten svarade inte på request_mission_phase: fungerar länken till styrenheten?</translation>
    </message>
</context>
<context>
    <name>ConnectionBar</name>
    <message>
        <source>Open</source>
        <translation>Öppna</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Stäng</translation>
    </message>
    <message>
        <source>Baud:</source>
        <translation>Baudhastighet:</translation>
    </message>
    <message>
        <source>Dialect:</source>
        <translation>Dialekt:</translation>
    </message>
    <message>
        <source>port, e.g. /dev/rfcomm0 or /dev/pts/3</source>
        <translation>port, t.ex. /dev/rfcomm0 eller /dev/pts/3</translation>
    </message>
    <message>
        <source>Choose a listed port or type any path (pseudo-terminals are not listed).</source>
        <translation>Välj en port i listan eller skriv en sökväg (pseudoterminaler listas inte).</translation>
    </message>
    <message>
        <source>standard</source>
        <translation>standard</translation>
    </message>
    <message>
        <source>2015 robot</source>
        <translation>2015 års robot</translation>
    </message>
    <message>
        <source>The protocol the robot speaks: standard, or that of the original 2015 robot (docs/protocol.md). Remembered for each port.</source>
        <translation>Protokollet roboten talar: standard, eller den ursprungliga robotens från 2015 (docs/protocol.md). Sparas för varje port.</translation>
    </message>
    <message>
        <source>Robot:</source>
        <translation>Robot:</translation>
    </message>
    <message>
        <source>Not connected.</source>
        <translation>Inte ansluten.</translation>
    </message>
    <message>
        <source>Simulated robot</source>
        <translation>Simulerad robot</translation>
    </message>
    <message>
        <source>Choose a port or type its path first.</source>
        <translation>Välj en port eller skriv dess sökväg först.</translation>
    </message>
    <message>
        <source>The baud rate must be a positive whole number (the robot uses 115200).</source>
        <translation>Baudhastigheten måste vara ett positivt heltal (roboten använder 115200).</translation>
    </message>
</context>
<context>
    <name>DialectCheck</name>
    <message>
        <source>2-byte odometry frames (0x41 and one byte)</source>
        <translation>odometriramar på 2 byte (0x41 och en byte)</translation>
    </message>
    <message>
        <source>the 2015 bus error report &apos;F&apos; &apos;E&apos; &apos;L&apos;</source>
        <translation>2015 års bussfelrapport &apos;F&apos; &apos;E&apos; &apos;L&apos;</translation>
    </message>
    <message>
        <source>3-byte odometry frames (0x41, distance, rotation)</source>
        <translation>odometriramar på 3 byte (0x41, sträcka, rotation)</translation>
    </message>
    <message>
        <source>reports only the standard robot sends (0x36, 0x37, 0xB1)</source>
        <translation>rapporter som bara standardroboten skickar (0x36, 0x37, 0xB1)</translation>
    </message>
</context>
<context>
    <name>DialectNotice</name>
    <message>
        <source>the 2015 robot&apos;s dialect</source>
        <translation>2015 års robots dialekt</translation>
    </message>
    <message>
        <source>the standard dialect</source>
        <translation>standarddialekten</translation>
    </message>
    <message>
        <source>Dismiss</source>
        <translation>Stäng</translation>
    </message>
    <message>
        <source>The robot&apos;s bytes look like %1: %2. The link decodes them as the other dialect (decoder errors).</source>
        <translation>Robotens byte ser ut som %1: %2. Länken avkodar dem som den andra dialekten (avkodningsfel).</translation>
    </message>
    <message>
        <source>Switch to 2015</source>
        <translation>Byt till 2015</translation>
    </message>
    <message>
        <source>Switch to standard</source>
        <translation>Byt till standard</translation>
    </message>
</context>
<context>
    <name>DistanceStep</name>
    <message>
        <source>Distance</source>
        <translation>Sträcka</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Drive forward 1 s</source>
        <translation>Kör framåt 1 s</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Klar</translation>
    </message>
    <message>
        <source>Mark the floor at the robot&apos;s front. Press Start, drive straight ahead in manual mode at least 30 cm, measure with a tape measure how far the robot went, enter it and press Done.</source>
        <translation>Markera golvet vid robotens front. Tryck Start, kör rakt fram i manuellt läge minst 30 cm, mät med måttband hur långt roboten kom, skriv in det och tryck Klar.</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Tape measure</source>
        <translation>Måttband</translation>
    </message>
</context>
<context>
    <name>DriveCommand</name>
    <message>
        <source>forward</source>
        <translation>rakt framåt</translation>
    </message>
    <message>
        <source>backward</source>
        <translation>bakåt</translation>
    </message>
    <message>
        <source>rotate left</source>
        <translation>rotera vänster</translation>
    </message>
    <message>
        <source>rotate right</source>
        <translation>rotera höger</translation>
    </message>
    <message>
        <source>forward left</source>
        <translation>framåt vänster</translation>
    </message>
    <message>
        <source>forward right</source>
        <translation>framåt höger</translation>
    </message>
</context>
<context>
    <name>EncoderCrossingStep</name>
    <message>
        <source>Encoder crossing</source>
        <translation>Pulsgivarnas korsning</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Drive forward-left 0.5 s</source>
        <translation>Kör framåt vänster 0,5 s</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Klar</translation>
    </message>
    <message>
        <source>Switch to manual mode. Press Start, then move the robot forward along a left curve, by hand or with Forward-left (Q), about 10 cm, and press Done. The odometry must count it as forward and as a left turn.</source>
        <translation>Byt till manuellt läge. Tryck Start, flytta sedan roboten framåt i en vänsterkurva, för hand eller med Framåt vänster (Q), ungefär 10 cm, och tryck Klar. Odometrin måste räkna det som framåt och som en vänstersväng.</translation>
    </message>
</context>
<context>
    <name>EventTimelineView</name>
    <message>
        <source>Time</source>
        <translation>Tid</translation>
    </message>
    <message>
        <source>Mission</source>
        <translation>Uppdrag</translation>
    </message>
    <message>
        <source>Event</source>
        <translation>Händelse</translation>
    </message>
    <message>
        <source>Session time: as the replay&apos;s clock counts</source>
        <translation>Sessionstid: som uppspelningens klocka räknar</translation>
    </message>
    <message>
        <source>Time since the mission&apos;s start</source>
        <translation>Tid sedan uppdragets start</translation>
    </message>
    <message>
        <source>%1 (%2 times)</source>
        <translation>%1 (%2 gånger)</translation>
    </message>
    <message>
        <source>Click an event to go there in the replay</source>
        <translation>Klicka på en händelse för att gå dit i uppspelningen</translation>
    </message>
</context>
<context>
    <name>GainSet</name>
    <message>
        <source>&quot;%1&quot; is missing</source>
        <translation>&quot;%1&quot; saknas</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be a whole number</source>
        <translation>&quot;%1&quot; måste vara ett heltal</translation>
    </message>
    <message>
        <source>&quot;%1&quot; %2: %3</source>
        <translation>&quot;%1&quot; %2: %3</translation>
    </message>
    <message>
        <source>%1, larger than a gain set (%2 at most)</source>
        <translation>%1, större än en parameteruppsättning (högst %2)</translation>
    </message>
    <message>
        <source>KP %1, KD %2, trim %3</source>
        <translation>KP %1, KD %2, trim %3</translation>
    </message>
    <message>
        <source>Give the set a name.</source>
        <translation>Ge uppsättningen ett namn.</translation>
    </message>
    <message>
        <source>A name has at most %1 characters.</source>
        <translation>Ett namn har högst %1 tecken.</translation>
    </message>
    <message>
        <source>A name is one line.</source>
        <translation>Ett namn är en rad.</translation>
    </message>
    <message>
        <source>not JSON: %1 at byte %2</source>
        <translation>inte JSON: %1 vid byte %2</translation>
    </message>
    <message>
        <source>not a gain set: the JSON is no object</source>
        <translation>ingen parameteruppsättning: JSON-texten är inget objekt</translation>
    </message>
    <message>
        <source>&quot;name&quot;: %1</source>
        <translation>&quot;name&quot;: %1</translation>
    </message>
    <message>
        <source>cannot read it: %1</source>
        <translation>kan inte läsa den: %1</translation>
    </message>
    <message>
        <source>The station has no data folder for gain sets.</source>
        <translation>Stationen har ingen datamapp för parameteruppsättningar.</translation>
    </message>
    <message>
        <source>The set &quot;%1&quot; is kept in %2 already; choose another name.</source>
        <translation>Uppsättningen &quot;%1&quot; finns redan i %2; välj ett annat namn.</translation>
    </message>
    <message>
        <source>cannot make the folder %1</source>
        <translation>kan inte skapa mappen %1</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>kan inte skriva %1: %2</translation>
    </message>
</context>
<context>
    <name>GainSetBar</name>
    <message>
        <source>Load</source>
        <translation>Läs in</translation>
    </message>
    <message>
        <source>Send set</source>
        <translation>Skicka</translation>
    </message>
    <message>
        <source>Save robot&apos;s gains</source>
        <translation>Spara robotens</translation>
    </message>
    <message>
        <source>Put the set&apos;s values into the fields above (nothing is sent)</source>
        <translation>Lägg uppsättningens värden i fälten ovan (inget skickas)</translation>
    </message>
    <message>
        <source>Send the set&apos;s KP, KD and trim, then check that the robot runs all three</source>
        <translation>Skicka uppsättningens KP, KD och trim, och kontrollera sedan att roboten kör med alla tre</translation>
    </message>
    <message>
        <source>name of a new set</source>
        <translation>namn på ny uppsättning</translation>
    </message>
    <message>
        <source>Keep what the robot reports it runs under this name</source>
        <translation>Spara det roboten rapporterar att den kör under detta namn</translation>
    </message>
    <message>
        <source>Loaded &quot;%1&quot; into the fields: %2. Send to change the robot.</source>
        <translation>&quot;%1&quot; inläst i fälten: %2. Skicka för att ändra roboten.</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>%1: refused</source>
        <translation>%1: nekad</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>Nekad: %1</translation>
    </message>
    <message>
        <source>Keep %1 (what the robot reports it runs) under this name</source>
        <translation>Spara %1 (det roboten rapporterar att den kör) under detta namn</translation>
    </message>
    <message>
        <source>The robot has not reported its settings yet</source>
        <translation>Roboten har inte rapporterat sina inställningar än</translation>
    </message>
    <message>
        <source>Nothing to save: the robot has not reported its settings yet.</source>
        <translation>Inget att spara: roboten har inte rapporterat sina inställningar än.</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>Inte sparad: %1</translation>
    </message>
    <message>
        <source>Saved &quot;%1&quot;: %2 (%3).</source>
        <translation>Sparade &quot;%1&quot;: %2 (%3).</translation>
    </message>
</context>
<context>
    <name>GamepadDriving</name>
    <message>
        <source>Gamepad: driving disabled: %1</source>
        <translation>Handkontroll: körning avstängd: %1</translation>
    </message>
    <message>
        <source>Gamepad: click the map or the pad to drive; then hold %1.</source>
        <translation>Handkontroll: klicka på kartan eller styrplattan för att köra; håll sedan %1.</translation>
    </message>
    <message>
        <source>Gamepad: hold %1 to drive with the left stick; %2 stops.</source>
        <translation>Handkontroll: håll %1 för att köra med vänster spak; %2 stoppar.</translation>
    </message>
    <message>
        <source>Gamepad: let the left stick back to the centre, then push it.</source>
        <translation>Handkontroll: släpp vänster spak till mitten, för den sedan.</translation>
    </message>
    <message>
        <source>Gamepad ready: push the left stick; let go of %1 to stop.</source>
        <translation>Handkontroll redo: för vänster spak; släpp %1 för att stoppa.</translation>
    </message>
    <message>
        <source>Gamepad ignored: centre the stick, then push it again.</source>
        <translation>Handkontrollen ignoreras: centrera spaken, för den sedan igen.</translation>
    </message>
    <message>
        <source>Gamepad driving: %1.</source>
        <translation>Handkontrollen kör: %1.</translation>
    </message>
    <message>
        <source>Gamepad: drives once the robot reports manual mode.</source>
        <translation>Handkontroll: kör när roboten rapporterar manuellt läge.</translation>
    </message>
</context>
<context>
    <name>GamepadMenu</name>
    <message>
        <source>Gamepad</source>
        <translation>Handkontroll</translation>
    </message>
    <message>
        <source>No gamepads: %1</source>
        <translation>Inga handkontroller: %1</translation>
    </message>
    <message>
        <source>No gamepad connected (plug one in to drive with it)</source>
        <translation>Ingen handkontroll ansluten (anslut en för att köra med den)</translation>
    </message>
    <message>
        <source>Hold %1 and push the left stick to drive; %2 stops</source>
        <translation>Håll %1 och för vänster spak för att köra; %2 stoppar</translation>
    </message>
    <message>
        <source>Gamepad: hold %1</source>
        <translation>Handkontroll: håll %1</translation>
    </message>
    <message>
        <source>the dead-man: the stick drives only while it is held; letting go stops</source>
        <translation>dödmansgreppet: spaken kör bara medan den hålls; att släppa stoppar</translation>
    </message>
    <message>
        <source>Gamepad: the left stick</source>
        <translation>Handkontroll: vänster spak</translation>
    </message>
    <message>
        <source>drive forward, backward, rotate left or right (with the dead-man held, after the stick has been at rest)</source>
        <translation>kör framåt, bakåt, rotera vänster eller höger (med dödmansgreppet hållet, efter att spaken varit i vila)</translation>
    </message>
    <message>
        <source>Gamepad: %1</source>
        <translation>Handkontroll: %1</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Stopp</translation>
    </message>
</context>
<context>
    <name>Gamepads</name>
    <message>
        <source>SDL could not start its gamepad support: %1</source>
        <translation>SDL kunde inte starta sitt stöd för handkontroller: %1</translation>
    </message>
    <message>
        <source>Gamepad %1</source>
        <translation>Handkontroll %1</translation>
    </message>
    <message>
        <source>this station was built without SDL2; install libsdl2-dev (scripts/install-deps.sh) and build it again to drive with a gamepad.</source>
        <translation>denna station byggdes utan SDL2; installera libsdl2-dev (scripts/install-deps.sh) och bygg om den för att köra med handkontroll.</translation>
    </message>
</context>
<context>
    <name>HeadingText</name>
    <message>
        <source>%1° (%2)</source>
        <translation>%1° (%2)</translation>
    </message>
    <message>
        <source>north</source>
        <translation>norr</translation>
    </message>
    <message>
        <source>north-west</source>
        <translation>nordväst</translation>
    </message>
    <message>
        <source>west</source>
        <translation>väster</translation>
    </message>
    <message>
        <source>south-west</source>
        <translation>sydväst</translation>
    </message>
    <message>
        <source>south</source>
        <translation>söder</translation>
    </message>
    <message>
        <source>south-east</source>
        <translation>sydost</translation>
    </message>
    <message>
        <source>east</source>
        <translation>öster</translation>
    </message>
    <message>
        <source>north-east</source>
        <translation>nordost</translation>
    </message>
</context>
<context>
    <name>IrIdentityStep</name>
    <message>
        <source>Which IR sensor is which</source>
        <translation>Vilken IR-sensor är vilken</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Covered</source>
        <translation>Täckt</translation>
    </message>
    <message>
        <source>Stand the robot with nothing within 30 cm of its sensors and press Start.</source>
        <translation>Ställ roboten utan något inom 30 cm från sensorerna och tryck Start.</translation>
    </message>
    <message>
        <source>no IR readings from the robot yet</source>
        <translation>inga IR-värden från roboten än</translation>
    </message>
    <message>
        <source>&lt;b&gt;Not seen:&lt;/b&gt; %1. Cover the sensor again.</source>
        <translation>&lt;b&gt;Inte sett:&lt;/b&gt; %1. Täck sensorn igen.</translation>
    </message>
    <message>
        <source>Hold a hand about 10 cm in front of the &lt;b&gt;%1&lt;/b&gt; sensor (marked red), press Covered, then take the hand away.</source>
        <translation>Håll en hand ungefär 10 cm framför sensorn &lt;b&gt;%1&lt;/b&gt; (röd markering), tryck Täckt och ta sedan bort handen.</translation>
    </message>
</context>
<context>
    <name>IrSensors</name>
    <message>
        <source>left rear</source>
        <translation>vänster bak</translation>
    </message>
    <message>
        <source>left front</source>
        <translation>vänster fram</translation>
    </message>
    <message>
        <source>right front</source>
        <translation>höger fram</translation>
    </message>
    <message>
        <source>right rear</source>
        <translation>höger bak</translation>
    </message>
    <message>
        <source>front</source>
        <translation>framåt</translation>
    </message>
    <message>
        <source>below range (&lt; %1 mm)</source>
        <translation>under mätområdet (&lt; %1 mm)</translation>
    </message>
    <message>
        <source>above range (&gt; %1 mm)</source>
        <translation>över mätområdet (&gt; %1 mm)</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
</context>
<context>
    <name>IrWallStep</name>
    <message>
        <source>IR sensors against a wall</source>
        <translation>IR-sensorer mot en vägg</translation>
    </message>
    <message>
        <source>Read</source>
        <translation>Läs</translation>
    </message>
    <message>
        <source>Hold a flat board square to the &lt;b&gt;%1&lt;/b&gt; sensor, %2 mm from it (measure from the sensor&apos;s face), and press Read.</source>
        <translation>Håll en plan skiva vinkelrätt mot sensorn &lt;b&gt;%1&lt;/b&gt;, %2 mm från den (mät från sensorns framsida), och tryck Läs.</translation>
    </message>
    <message>
        <source>no IR readings from the robot yet</source>
        <translation>inga IR-värden från roboten än</translation>
    </message>
</context>
<context>
    <name>KeyboardHelpDialog</name>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Kortkommandon</translation>
    </message>
    <message>
        <source>Driving is armed while the map or the Manual driving pad has the keyboard focus (click it, or Tab to it). Anywhere else the keys belong to the control under the focus and never drive.</source>
        <translation>Körning är aktiverad när kartan eller styrplattan för manuell körning har tangentbordsfokus (klicka på den eller gå dit med Tab). Annars hör tangenterna till kontrollen med fokus och kör aldrig.</translation>
    </message>
    <message>
        <source>open a recording</source>
        <translation>öppna en inspelning</translation>
    </message>
    <message>
        <source>quit</source>
        <translation>avsluta</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Åtgärd</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Stäng</translation>
    </message>
    <message>
        <source>Keys and buttons</source>
        <translation>Tangenter och knappar</translation>
    </message>
</context>
<context>
    <name>LanguageMenu</name>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Språk</translation>
    </message>
    <message>
        <source>&amp;System language</source>
        <translation>S&amp;ystemets språk</translation>
    </message>
    <message>
        <source>The language changes at the next start of the station.</source>
        <translation>Språket byts nästa gång stationen startas.</translation>
    </message>
</context>
<context>
    <name>Link</name>
    <message>
        <source>Not connected.</source>
        <translation>Inte ansluten.</translation>
    </message>
</context>
<context>
    <name>LinkBanner</name>
    <message>
        <source>Link lost: %1</source>
        <translation>Länken förlorad: %1</translation>
    </message>
    <message>
        <source>Link lost: %1 What you see is from before the loss.</source>
        <translation>Länken förlorad: %1 Det du ser är från före förlusten.</translation>
    </message>
    <message>
        <source>Link back: %1</source>
        <translation>Länken tillbaka: %1</translation>
    </message>
</context>
<context>
    <name>LinkHealth</name>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 min</source>
        <translation>%1 min</translation>
    </message>
    <message>
        <source>no link</source>
        <translation>ingen länk</translation>
    </message>
    <message>
        <source>live</source>
        <translation>aktiv</translation>
    </message>
    <message>
        <source>quiet</source>
        <translation>tyst</translation>
    </message>
    <message>
        <source>lost</source>
        <translation>förlorad</translation>
    </message>
</context>
<context>
    <name>LinkState</name>
    <message>
        <source>closed</source>
        <translation>stängd</translation>
    </message>
    <message>
        <source>opening</source>
        <translation>öppnar</translation>
    </message>
    <message>
        <source>open</source>
        <translation>öppen</translation>
    </message>
    <message>
        <source>lost</source>
        <translation>förlorad</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>misslyckad</translation>
    </message>
</context>
<context>
    <name>LinkStatusBar</name>
    <message>
        <source>Frames with readings no robot can produce (a lost byte on the link): kept out of the map, the sensors and the plot, marked in the inspector</source>
        <translation>Ramar med värden som ingen robot kan ge (en förlorad byte på länken): hålls utanför kartan, sensorerna och diagrammet, markeras i protokollvyn</translation>
    </message>
    <message>
        <source>%1 · last message under 1 s ago</source>
        <translation>%1 · senaste meddelandet för under 1 s sedan</translation>
    </message>
    <message>
        <source>%1 · no message yet</source>
        <translation>%1 · inget meddelande än</translation>
    </message>
    <message>
        <source>%1 · last message %2 ago</source>
        <translation>%1 · senaste meddelandet för %2 sedan</translation>
    </message>
    <message>
        <source>Link: %1</source>
        <translation>Länk: %1</translation>
    </message>
    <message>
        <source>in %1 · out %2 · %3</source>
        <translation>in %1 · ut %2 · %3</translation>
    </message>
    <message>
        <source>msg</source>
        <translation>medd.</translation>
    </message>
    <message>
        <source>errors: %1</source>
        <translation>fel: %1</translation>
    </message>
    <message>
        <source> · %1 messages not shown (too fast; all recorded)</source>
        <translation> · %1 meddelanden visas inte (för snabbt; alla inspelade)</translation>
    </message>
    <message>
        <source>suspect frames: %1</source>
        <translation>misstänkta ramar: %1</translation>
    </message>
    <message>
        <source>unknown header</source>
        <translation>okänd header</translation>
    </message>
    <message>
        <source>invalid payload</source>
        <translation>ogiltigt innehåll</translation>
    </message>
    <message>
        <source>truncated</source>
        <translation>avkortad</translation>
    </message>
    <message>
        <source>Decoder errors: %1</source>
        <translation>Avkodningsfel: %1</translation>
    </message>
    <message>
        <source>errors: none</source>
        <translation>fel: inga</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>Ronny ground station</source>
        <translation>Ronny markstation</translation>
    </message>
    <message>
        <source>Recording to %1</source>
        <translation>Spelar in till %1</translation>
    </message>
    <message>
        <source>Not recording: %1</source>
        <translation>Spelar inte in: %1</translation>
    </message>
    <message>
        <source>Replay</source>
        <translation>Uppspelning</translation>
    </message>
    <message>
        <source>Manual driving</source>
        <translation>Manuell körning</translation>
    </message>
    <message>
        <source>Sensors</source>
        <translation>Sensorer</translation>
    </message>
    <message>
        <source>Tuning</source>
        <translation>Reglering</translation>
    </message>
    <message>
        <source>Simulator</source>
        <translation>Simulatorn</translation>
    </message>
    <message>
        <source>Sensor history</source>
        <translation>Historik</translation>
    </message>
    <message>
        <source>Inspector</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>Sessioner</translation>
    </message>
    <message>
        <source>Events</source>
        <translation>Händelser</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Roboten</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Arkiv</translation>
    </message>
    <message>
        <source>&amp;Open recording...</source>
        <translation>&amp;Öppna inspelning...</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Avsluta</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Visa</translation>
    </message>
    <message>
        <source>&amp;Reset layout</source>
        <translation>Å&amp;terställ layouten</translation>
    </message>
    <message>
        <source>&amp;Map</source>
        <translation>&amp;Karta</translation>
    </message>
    <message>
        <source>&amp;Reset map</source>
        <translation>&amp;Nollställ kartan</translation>
    </message>
    <message>
        <source>&amp;Keep map on new link</source>
        <translation>&amp;Behåll kartan vid ny länk</translation>
    </message>
    <message>
        <source>&amp;Drive</source>
        <translation>&amp;Körning</translation>
    </message>
    <message>
        <source>&amp;Stop</source>
        <translation>&amp;Stopp</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hjälp</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>&amp;Kortkommandon</translation>
    </message>
    <message>
        <source>&amp;About Ronny Ground Station</source>
        <translation>&amp;Om Ronny markstation</translation>
    </message>
    <message>
        <source>Open a session recording</source>
        <translation>Öppna en sessionsinspelning</translation>
    </message>
    <message>
        <source>Session recordings (*.ronnyrec);;All files (*)</source>
        <translation>Sessionsinspelningar (*.ronnyrec);;Alla filer (*)</translation>
    </message>
    <message>
        <source>%1 Choose another port, maze or recording (File &gt; Open recording...).</source>
        <translation>%1 Välj en annan port, labyrint eller inspelning (Arkiv &gt; Öppna inspelning...).</translation>
    </message>
    <message>
        <source>M&amp;ission</source>
        <translation>&amp;Uppdrag</translation>
    </message>
    <message>
        <source>Mission &amp;report</source>
        <translation>Uppdrags&amp;rapport</translation>
    </message>
    <message>
        <source>&amp;Robot</source>
        <translation>&amp;Robot</translation>
    </message>
    <message>
        <source>&amp;Bring-up...</source>
        <translation>&amp;Idrifttagning...</translation>
    </message>
</context>
<context>
    <name>MapPanel</name>
    <message>
        <source>robot</source>
        <translation>robot</translation>
    </message>
    <message>
        <source>goal</source>
        <translation>nödställda</translation>
    </message>
    <message>
        <source>wall seen by the station (not reported by the robot)</source>
        <translation>vägg sedd av stationen (inte rapporterad av roboten)</translation>
    </message>
    <message>
        <source>unexplored</source>
        <translation>outforskad</translation>
    </message>
    <message>
        <source>drivable</source>
        <translation>körbar</translation>
    </message>
    <message>
        <source>wall</source>
        <translation>vägg</translation>
    </message>
    <message>
        <source>Reset map</source>
        <translation>Nollställ kartan</translation>
    </message>
    <message>
        <source>Keep on new link</source>
        <translation>Behåll vid ny länk</translation>
    </message>
    <message>
        <source>When a link is opened, keep the map of the previous session (the robot sends its map again only at the end of a mission)</source>
        <translation>Behåll förra sessionens karta när en länk öppnas (roboten skickar sin karta igen först i slutet av ett uppdrag)</translation>
    </message>
    <message>
        <source>Forget every square received so far, the walls the station saw and the path</source>
        <translation>Glöm alla rutor som tagits emot hittills, väggarna stationen sett och vägen</translation>
    </message>
    <message>
        <source>%1 drivable, %2 walls%3%4</source>
        <translation>%1 körbara, %2 väggar%3%4</translation>
    </message>
    <message>
        <source>, %1 seen by the station</source>
        <translation>, %1 sedda av stationen</translation>
    </message>
    <message>
        <source>, goal found</source>
        <translation>, nödställd funnen</translation>
    </message>
    <message>
        <source>x %1, y %2: %3</source>
        <translation>x %1, y %2: %3</translation>
    </message>
    <message>
        <source>Point at a square for its coordinates.</source>
        <translation>Peka på en ruta för dess koordinater.</translation>
    </message>
</context>
<context>
    <name>MapView</name>
    <message>
        <source>the link is closed: this is where the robot was when it closed</source>
        <translation>länken är stängd: här var roboten när den stängdes</translation>
    </message>
    <message>
        <source>the link is lost: this is where the robot was</source>
        <translation>länken är förlorad: här var roboten</translation>
    </message>
    <message>
        <source>the link is lost: this is where the robot was %1 ago</source>
        <translation>länken är förlorad: här var roboten för %1 sedan</translation>
    </message>
    <message>
        <source>nothing has come from the robot for %1: this is where it was then</source>
        <translation>inget har kommit från roboten på %1: här var den då</translation>
    </message>
    <message>
        <source>its position is not known: it drove in manual mode, and the 2015 robot&apos;s odometry says how far but not which way; this is where it was last known</source>
        <translation>dess position är okänd: den körde i manuellt läge, och 2015 års robots odometri säger hur långt men inte åt vilket håll; här var den senast känd</translation>
    </message>
    <message>
        <source>Robot at x %1 mm, y %2 mm (square %3, %4), heading %5</source>
        <translation>Roboten vid x %1 mm, y %2 mm (ruta %3, %4), riktning %5</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>okänd</translation>
    </message>
    <message>
        <source>Position from %1, heading from %2</source>
        <translation>Position från %1, riktning från %2</translation>
    </message>
    <message>
        <source>Grey: %1.</source>
        <translation>Grå: %1.</translation>
    </message>
</context>
<context>
    <name>MessageBanner</name>
    <message>
        <source>Details...</source>
        <translation>Detaljer...</translation>
    </message>
    <message>
        <source>Dismiss</source>
        <translation>Stäng</translation>
    </message>
    <message>
        <source>Show the whole message</source>
        <translation>Visa hela meddelandet</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Meddelande</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Stäng</translation>
    </message>
</context>
<context>
    <name>MissionPhase</name>
    <message>
        <source>waiting for the start</source>
        <translation>väntar på start</translation>
    </message>
    <message>
        <source>entering the maze</source>
        <translation>kör in i labyrinten</translation>
    </message>
    <message>
        <source>searching</source>
        <translation>utforskar</translation>
    </message>
    <message>
        <source>returning</source>
        <translation>återvänder till start</translation>
    </message>
    <message>
        <source>fetching the supplies</source>
        <translation>hämtar förnödenheterna</translation>
    </message>
    <message>
        <source>delivering</source>
        <translation>levererar</translation>
    </message>
    <message>
        <source>leaving the supplies</source>
        <translation>lämnar förnödenheterna</translation>
    </message>
    <message>
        <source>leaving the maze</source>
        <translation>kör ut ur labyrinten</translation>
    </message>
    <message>
        <source>done</source>
        <translation>klar</translation>
    </message>
    <message>
        <source>aborted: manual switch</source>
        <translation>avbrutet: manuellt läge</translation>
    </message>
    <message>
        <source>aborted: collision</source>
        <translation>avbrutet: kollision</translation>
    </message>
    <message>
        <source>aborted: stall</source>
        <translation>avbrutet: fastkörd</translation>
    </message>
    <message>
        <source>manual</source>
        <translation>manuellt</translation>
    </message>
</context>
<context>
    <name>MissionReportWindow</name>
    <message>
        <source>Mission report</source>
        <translation>Uppdragsrapport</translation>
    </message>
    <message>
        <source>Saved: %1</source>
        <translation>Sparad: %1</translation>
    </message>
    <message>
        <source>Problem: %1</source>
        <translation>Problem: %1</translation>
    </message>
    <message>
        <source>No report could be drawn.</source>
        <translation>Ingen rapport kunde ritas.</translation>
    </message>
</context>
<context>
    <name>MissionReporter</name>
    <message>
        <source>%1 cannot be read</source>
        <translation>%1 kan inte läsas</translation>
    </message>
    <message>
        <source>%1 is not a readable recording</source>
        <translation>%1 är ingen läsbar inspelning</translation>
    </message>
</context>
<context>
    <name>MissionReports</name>
    <message>
        <source>No mission report: nothing is recorded or replayed.</source>
        <translation>Ingen uppdragsrapport: inget spelas in eller upp.</translation>
    </message>
    <message>
        <source>Making the mission report of %1...</source>
        <translation>Gör uppdragsrapporten för %1...</translation>
    </message>
    <message>
        <source>Mission report: %1</source>
        <translation>Uppdragsrapport: %1</translation>
    </message>
    <message>
        <source>Mission report (%1) saved: %2</source>
        <translation>Uppdragsrapporten (%1) sparad: %2</translation>
    </message>
</context>
<context>
    <name>MissionStrip</name>
    <message>
        <source>replay</source>
        <translation>uppspelning</translation>
    </message>
    <message>
        <source>Phase</source>
        <translation>Tillstånd</translation>
    </message>
    <message>
        <source>What the robot is doing: as it reports, or &quot;inferred&quot; from what it sends (2015 robot)</source>
        <translation>Vad roboten gör: som den rapporterar, eller &quot;härlett&quot; ur det den skickar (2015 års robot)</translation>
    </message>
    <message>
        <source>Clock</source>
        <translation>Klocka</translation>
    </message>
    <message>
        <source>Mission clock: from the start button (or the first motion) to the end of the rescue</source>
        <translation>Uppdragets klocka: från startknappen (eller första rörelsen) till undsättningens slut</translation>
    </message>
    <message>
        <source>Score</source>
        <translation>Poäng</translation>
    </message>
    <message>
        <source>Mapping time + 3 x rescue time with the competition&apos;s penalties and bonus; while the mission runs, the score if it ended now</source>
        <translation>Karteringstid + 3 x undsättningstid med tävlingens straff och bonus; under uppdraget poängen om det slutade nu</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Länk</translation>
    </message>
    <message>
        <source>The link to the robot: live, quiet (nothing for half a second), lost, or a replay</source>
        <translation>Länken till roboten: live, tyst (inget på en halv sekund), förlorad eller en uppspelning</translation>
    </message>
    <message>
        <source>Mapping</source>
        <translation>Kartering</translation>
    </message>
    <message>
        <source>From the start to the robot&apos;s crossing of the start line after mapping</source>
        <translation>Från starten tills roboten passerar startlinjen efter karteringen</translation>
    </message>
    <message>
        <source>Rescue</source>
        <translation>Undsättning</translation>
    </message>
    <message>
        <source>From the end of mapping until the robot is fully back across the start line</source>
        <translation>Från karteringens slut tills roboten är helt tillbaka över startlinjen</translation>
    </message>
    <message>
        <source>Explored</source>
        <translation>Utforskat</translation>
    </message>
    <message>
        <source>Drivable squares the robot has mapped, of the maze&apos;s drivable squares when the station knows the maze</source>
        <translation>Körbara rutor roboten har kartlagt, av labyrintens körbara rutor när stationen känner labyrinten</translation>
    </message>
    <message>
        <source>Goal found</source>
        <translation>Nödställd funnen</translation>
    </message>
    <message>
        <source>Whether the robot has found the goal</source>
        <translation>Om roboten har funnit de nödställda</translation>
    </message>
    <message>
        <source>Supplies</source>
        <translation>Förnödenheter</translation>
    </message>
    <message>
        <source>picked up</source>
        <translation>upplockade</translation>
    </message>
    <message>
        <source>Whether the supplies were picked up and delivered into the goal</source>
        <translation>Om förnödenheterna plockades upp och levererades till målrutan</translation>
    </message>
</context>
<context>
    <name>MissionTexts</name>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 so far</source>
        <translation>%1 hittills</translation>
    </message>
    <message>
        <source>%1 (inferred)</source>
        <translation>%1 (härlett)</translation>
    </message>
    <message>
        <source>no mission yet</source>
        <translation>inget uppdrag än</translation>
    </message>
    <message>
        <source>%1 s (over 5 min)</source>
        <translation>%1 s (över 5 min)</translation>
    </message>
    <message>
        <source>%1 s (aborted)</source>
        <translation>%1 s (avbrutet)</translation>
    </message>
    <message>
        <source>%1 s (not delivered)</source>
        <translation>%1 s (ej levererat)</translation>
    </message>
    <message>
        <source>mapping %1 + 3 x rescue %2; the rules score %3 s until both are known and within 5 minutes</source>
        <translation>kartering %1 + 3 x undsättning %2; reglerna ger %3 s tills båda är kända och inom 5 minuter</translation>
    </message>
    <message>
        <source>mapping %1 + 3 x rescue %2 + penalties %3 - bonus %4</source>
        <translation>kartering %1 + 3 x undsättning %2 + straff %3 - bonus %4</translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation>%1 av %2</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <source>no</source>
        <translation>nej</translation>
    </message>
    <message>
        <source>delivered</source>
        <translation>levererade</translation>
    </message>
    <message>
        <source>picked up</source>
        <translation>upplockade</translation>
    </message>
    <message>
        <source>incomplete</source>
        <translation>ofullständigt</translation>
    </message>
    <message>
        <source>completed</source>
        <translation>fullföljt</translation>
    </message>
    <message>
        <source>over the time limit</source>
        <translation>över tidsgränsen</translation>
    </message>
    <message>
        <source>finished without a delivery</source>
        <translation>avslutat utan leverans</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>avbrutet</translation>
    </message>
</context>
<context>
    <name>NoteDelegate</name>
    <message>
        <source>What to remember about this run (Ctrl+Return keeps it, Escape drops the change)</source>
        <translation>Vad som ska minnas om denna körning (Ctrl+Retur sparar, Escape kastar ändringen)</translation>
    </message>
</context>
<context>
    <name>PlausibilityCheck</name>
    <message>
        <source>%1 %2 mm is outside what the sensor measures (%3-%4 mm)</source>
        <translation>%1 %2 mm ligger utanför vad sensorn mäter (%3-%4 mm)</translation>
    </message>
</context>
<context>
    <name>ProtocolInspector</name>
    <message>
        <source>both directions</source>
        <translation>båda riktningarna</translation>
    </message>
    <message>
        <source>PC → robot</source>
        <translation>PC → robot</translation>
    </message>
    <message>
        <source>robot → PC</source>
        <translation>robot → PC</translation>
    </message>
    <message>
        <source>Show the messages of one direction only</source>
        <translation>Visa bara meddelanden i en riktning</translation>
    </message>
    <message>
        <source>Show the checked message types only (none checked: all)</source>
        <translation>Visa bara de markerade meddelandetyperna (ingen markerad: alla)</translation>
    </message>
    <message>
        <source>all types</source>
        <translation>alla typer</translation>
    </message>
    <message>
        <source>text in header, type or fields</source>
        <translation>text i header, typ eller fält</translation>
    </message>
    <message>
        <source>%1 types</source>
        <translation>%1 typer</translation>
    </message>
</context>
<context>
    <name>ProtocolLog</name>
    <message>
        <source>error</source>
        <translation>fel</translation>
    </message>
    <message>
        <source>%1  suspect: %2</source>
        <translation>%1  misstänkt: %2</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>tid (s)</translation>
    </message>
    <message>
        <source>dir</source>
        <translation>riktn.</translation>
    </message>
    <message>
        <source>header</source>
        <translation>header</translation>
    </message>
    <message>
        <source>type</source>
        <translation>typ</translation>
    </message>
    <message>
        <source>fields</source>
        <translation>fält</translation>
    </message>
</context>
<context>
    <name>RecordingNotice</name>
    <message>
        <source>&lt;b&gt;Not recording:&lt;/b&gt; %1&lt;br&gt;Free space on the disk, make the session folder writable, or start the station with another --session-dir. Recording starts again by itself, into a new file, as soon as it can.</source>
        <translation>&lt;b&gt;Spelar inte in:&lt;/b&gt; %1&lt;br&gt;Frigör utrymme på disken, gör sessionsmappen skrivbar eller starta stationen med en annan --session-dir. Inspelningen startar igen av sig själv, i en ny fil, så snart den kan.</translation>
    </message>
</context>
<context>
    <name>RegulatorTuning</name>
    <message>
        <source>%1 (sent, not yet confirmed; robot reported %2)</source>
        <translation>%1 (skickat, inte bekräftat än; roboten rapporterade %2)</translation>
    </message>
    <message>
        <source>%1 (sent, not yet confirmed)</source>
        <translation>%1 (skickat, inte bekräftat än)</translation>
    </message>
    <message>
        <source>unknown (last sent %1 at %2)</source>
        <translation>okänt (senast skickat %1 vid %2)</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>okänt</translation>
    </message>
    <message>
        <source>asked the robot for its settings</source>
        <translation>bad roboten om dess inställningar</translation>
    </message>
    <message>
        <source>sent %1 %2</source>
        <translation>skickade %1 %2</translation>
    </message>
    <message>
        <source>robot reports KP %1, KD %2, trim %3</source>
        <translation>roboten rapporterar KP %1, KD %2, trim %3</translation>
    </message>
</context>
<context>
    <name>ReplayControls</name>
    <message>
        <source>Play</source>
        <translation>Spela</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Stega</translation>
    </message>
    <message>
        <source>|&lt;</source>
        <translation>|&lt;</translation>
    </message>
    <message>
        <source>&gt;|</source>
        <translation>&gt;|</translation>
    </message>
    <message>
        <source>Jump to the start</source>
        <translation>Hoppa till början</translation>
    </message>
    <message>
        <source>Jump to the end</source>
        <translation>Hoppa till slutet</translation>
    </message>
    <message>
        <source>Replay the next received message</source>
        <translation>Spela upp nästa mottagna meddelande</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Paus</translation>
    </message>
    <message>
        <source>No replay</source>
        <translation>Ingen uppspelning</translation>
    </message>
    <message>
        <source>%1, seeking... %2 %</source>
        <translation>%1, söker... %2 %</translation>
    </message>
    <message>
        <source>reading the recording... %1 %</source>
        <translation>läser inspelningen... %1 %</translation>
    </message>
    <message>
        <source>The file is %1</source>
        <translation>Filen är %1</translation>
    </message>
</context>
<context>
    <name>ReplayCursor</name>
    <message>
        <source>cannot read %1: %2</source>
        <translation>kan inte läsa %1: %2</translation>
    </message>
    <message>
        <source>not a session recording</source>
        <translation>ingen sessionsinspelning</translation>
    </message>
    <message>
        <source>cannot replay %1: %2</source>
        <translation>kan inte spela upp %1: %2</translation>
    </message>
</context>
<context>
    <name>ReplayLink</name>
    <message>
        <source>replay of %1</source>
        <translation>uppspelning av %1</translation>
    </message>
    <message>
        <source>replay of %1, started at an unknown time</source>
        <translation>uppspelning av %1, startad vid okänd tid</translation>
    </message>
    <message>
        <source>replay of %1, started %2</source>
        <translation>uppspelning av %1, startad %2</translation>
    </message>
    <message>
        <source>Replaying %1.</source>
        <translation>Spelar upp %1.</translation>
    </message>
    <message>
        <source>Replay closed.</source>
        <translation>Uppspelningen stängd.</translation>
    </message>
</context>
<context>
    <name>ReplayMarks</name>
    <message>
        <source>mission</source>
        <translation>uppdrag</translation>
    </message>
    <message>
        <source>mode change</source>
        <translation>lägesbyte</translation>
    </message>
    <message>
        <source>goal found</source>
        <translation>nödställd funnen</translation>
    </message>
    <message>
        <source>link silent or back</source>
        <translation>länken tyst eller tillbaka</translation>
    </message>
    <message>
        <source>collision</source>
        <translation>kollision</translation>
    </message>
    <message>
        <source>suspect frames</source>
        <translation>misstänkta ramar</translation>
    </message>
    <message>
        <source>decoder errors</source>
        <translation>avkodningsfel</translation>
    </message>
    <message>
        <source>file damage</source>
        <translation>skadad fil</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1 (%2 times)</source>
        <translation>%1 (%2 gånger)</translation>
    </message>
    <message>
        <source>damaged bytes skipped before byte %1</source>
        <translation>skadade byte överhoppade före byte %1</translation>
    </message>
    <message>
        <source>the file ends in damaged bytes</source>
        <translation>filen slutar med skadade byte</translation>
    </message>
</context>
<context>
    <name>RobotDrawing</name>
    <message>
        <source>no reading yet</source>
        <translation>inget värde än</translation>
    </message>
    <message>
        <source>no readings yet</source>
        <translation>inga värden än</translation>
    </message>
</context>
<context>
    <name>RotationStep</name>
    <message>
        <source>Rotation</source>
        <translation>Rotation</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Klar</translation>
    </message>
    <message>
        <source>Mark the robot&apos;s heading on the floor. Press Start, turn in place in manual mode (A or D) two or more full turns until the robot faces the mark again, enter the angle turned (360 for each full turn) and press Done.</source>
        <translation>Markera robotens riktning på golvet. Tryck Start, vrid på stället i manuellt läge (A eller D) två eller fler hela varv tills roboten pekar mot markeringen igen, skriv in den vridna vinkeln (360 för varje helt varv) och tryck Klar.</translation>
    </message>
    <message>
        <source> degrees</source>
        <translation> grader</translation>
    </message>
    <message>
        <source>Angle turned</source>
        <translation>Vriden vinkel</translation>
    </message>
</context>
<context>
    <name>RunOverlay</name>
    <message>
        <source>Save PNG...</source>
        <translation>Spara PNG...</translation>
    </message>
    <message>
        <source>Save CSV...</source>
        <translation>Spara CSV...</translation>
    </message>
    <message>
        <source>Runs side by side</source>
        <translation>Körningar sida vid sida</translation>
    </message>
    <message>
        <source>IR sensor:</source>
        <translation>IR-sensor:</translation>
    </message>
    <message>
        <source>settings not reported</source>
        <translation>inställningarna ej rapporterade</translation>
    </message>
    <message>
        <source> (changed during the run)</source>
        <translation> (ändrades under körningen)</translation>
    </message>
    <message>
        <source>no start button seen: aligned at its first reading</source>
        <translation>ingen startknapp sedd: justerad efter första värdet</translation>
    </message>
    <message>
        <source>cut after %1 readings</source>
        <translation>avkortad efter %1 värden</translation>
    </message>
    <message numerus="yes">
        <source>Reading %n recording(s)...</source>
        <translation>
            <numerusform>Läser %n inspelning...</numerusform>
            <numerusform>Läser %n inspelningar...</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source> %n more not shown: %1 runs at most side by side.</source>
        <translation>
            <numerusform> %n till visas inte: högst %1 körningar sida vid sida.</numerusform>
            <numerusform> %n till visas inte: högst %1 körningar sida vid sida.</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>Not shown: %1</source>
        <translation>Visas inte: %1</translation>
    </message>
    <message>
        <source>cannot write the image %1</source>
        <translation>kan inte skriva bilden %1</translation>
    </message>
    <message>
        <source>cannot write %1</source>
        <translation>kan inte skriva %1</translation>
    </message>
    <message>
        <source>Save the runs as an image</source>
        <translation>Spara körningarna som en bild</translation>
    </message>
    <message>
        <source>Save the runs as CSV</source>
        <translation>Spara körningarna som CSV</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG-bilder (*.png)</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV-filer (*.csv)</translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation>Sparade %1.</translation>
    </message>
</context>
<context>
    <name>RunOverlayPlot</name>
    <message>
        <source>regulator error e (mm): left of the line &gt; 0</source>
        <translation>reglerfel e (mm): vänster om linjen &gt; 0</translation>
    </message>
    <message>
        <source>IR %1 (mm)</source>
        <translation>IR %1 (mm)</translation>
    </message>
    <message>
        <source>time since the start button</source>
        <translation>tid sedan startknappen</translation>
    </message>
</context>
<context>
    <name>SensorHistory</name>
    <message>
        <source>distance driven</source>
        <translation>körd sträcka</translation>
    </message>
</context>
<context>
    <name>SensorPanel</name>
    <message>
        <source>not known yet</source>
        <translation>inte känt än</translation>
    </message>
    <message>
        <source>Mode:</source>
        <translation>Läge:</translation>
    </message>
    <message>
        <source>Distance driven (net):</source>
        <translation>Körd sträcka (netto):</translation>
    </message>
    <message>
        <source>Odometer:</source>
        <translation>Vägmätare:</translation>
    </message>
    <message>
        <source>Heading:</source>
        <translation>Riktning:</translation>
    </message>
    <message>
        <source>Degrees counter-clockwise from the map&apos;s north, dead-reckoned from odometry</source>
        <translation>Grader moturs från kartans norr, beräknat ur odometrin (död räkning)</translation>
    </message>
    <message>
        <source>Tape found:</source>
        <translation>Tejp funnen:</translation>
    </message>
    <message>
        <source>Tape reference:</source>
        <translation>Tejpreferens:</translation>
    </message>
    <message>
        <source>Bus health:</source>
        <translation>Bussens hälsa:</translation>
    </message>
    <message>
        <source>unknown (the 2015 robot&apos;s odometry has no rotation)</source>
        <translation>okänd (2015 års robots odometri har ingen rotation)</translation>
    </message>
    <message>
        <source>the link is lost</source>
        <translation>länken är förlorad</translation>
    </message>
    <message>
        <source>the link is quiet</source>
        <translation>länken är tyst</translation>
    </message>
    <message>
        <source>Not current: %1; no message yet.</source>
        <translation>Inte aktuellt: %1; inget meddelande än.</translation>
    </message>
    <message>
        <source>Not current: %1; the last message came %2 ago.</source>
        <translation>Inte aktuellt: %1; senaste meddelandet kom för %2 sedan.</translation>
    </message>
    <message>
        <source>%1 mm (%2 m)</source>
        <translation>%1 mm (%2 m)</translation>
    </message>
    <message>
        <source>%1 lost arbitration, %2 retries, %3 dropped, %4 UART overruns</source>
        <translation>%1 förlorade arbitreringar, %2 omsändningar, %3 tappade, %4 UART-överskridningar</translation>
    </message>
    <message>
        <source>not reported</source>
        <translation>ej rapporterat</translation>
    </message>
    <message>
        <source>not yet</source>
        <translation>inte än</translation>
    </message>
    <message>
        <source>yes (once)</source>
        <translation>ja (en gång)</translation>
    </message>
    <message>
        <source>yes (%1 times)</source>
        <translation>ja (%1 gånger)</translation>
    </message>
    <message>
        <source>not reported yet</source>
        <translation>inte rapporterat än</translation>
    </message>
    <message>
        <source>autonomous</source>
        <translation>autonomt</translation>
    </message>
    <message>
        <source>manual</source>
        <translation>manuellt</translation>
    </message>
</context>
<context>
    <name>SensorPlot</name>
    <message>
        <source>-</source>
        <translation>-</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>%1 s: %2</source>
        <translation>%1 s: %2</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>kan inte skriva %1: %2</translation>
    </message>
    <message>
        <source>cannot write the image %1</source>
        <translation>kan inte skriva bilden %1</translation>
    </message>
    <message>
        <source>IR mm</source>
        <translation>IR mm</translation>
    </message>
    <message>
        <source>driven mm</source>
        <translation>körda mm</translation>
    </message>
    <message>
        <source>paused</source>
        <translation>pausad</translation>
    </message>
</context>
<context>
    <name>SensorPlotPanel</name>
    <message>
        <source>Pause</source>
        <translation>Paus</translation>
    </message>
    <message>
        <source>keep 1 min</source>
        <translation>behåll 1 min</translation>
    </message>
    <message>
        <source>keep 10 min</source>
        <translation>behåll 10 min</translation>
    </message>
    <message>
        <source>keep 30 min</source>
        <translation>behåll 30 min</translation>
    </message>
    <message>
        <source>keep 2 h</source>
        <translation>behåll 2 h</translation>
    </message>
    <message>
        <source>keep the whole session</source>
        <translation>behåll hela sessionen</translation>
    </message>
    <message>
        <source>CSV...</source>
        <translation>CSV...</translation>
    </message>
    <message>
        <source>PNG...</source>
        <translation>PNG...</translation>
    </message>
    <message>
        <source>Export the shown range as CSV</source>
        <translation>Exportera det visade intervallet som CSV</translation>
    </message>
    <message>
        <source>Export the plot as a PNG image</source>
        <translation>Exportera diagrammet som PNG-bild</translation>
    </message>
    <message>
        <source>Follow</source>
        <translation>Följ</translation>
    </message>
    <message>
        <source>Export the shown range</source>
        <translation>Exportera det visade intervallet</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV-filer (*.csv)</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Sparade %1</translation>
    </message>
    <message>
        <source>Export the plot</source>
        <translation>Exportera diagrammet</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG-bilder (*.png)</translation>
    </message>
</context>
<context>
    <name>SerialErrorAdvice</name>
    <message>
        <source>Add yourself to the dialout group and log in again</source>
        <translation>Lägg till dig själv i gruppen dialout och logga in igen</translation>
    </message>
    <message>
        <source>Check that the robot is paired and its port bound (rfcomm bind)</source>
        <translation>Kontrollera att roboten är parkopplad och dess port bunden (rfcomm bind)</translation>
    </message>
    <message>
        <source>Close the other program that has the port open</source>
        <translation>Stäng det andra programmet som har porten öppen</translation>
    </message>
    <message>
        <source>Check the robot&apos;s power and Bluetooth range; the station retries by itself</source>
        <translation>Kontrollera robotens ström och Bluetooth-räckvidd; stationen försöker igen av sig själv</translation>
    </message>
    <message>
        <source>%1 (see docs/connecting.md#%2).</source>
        <translation>%1 (se docs/connecting.md#%2).</translation>
    </message>
    <message>
        <source>permission denied</source>
        <translation>åtkomst nekad</translation>
    </message>
    <message>
        <source>the device does not exist</source>
        <translation>enheten finns inte</translation>
    </message>
    <message>
        <source>the port is busy</source>
        <translation>porten är upptagen</translation>
    </message>
    <message>
        <source>this is not a serial port (%1)</source>
        <translation>detta är ingen serieport (%1)</translation>
    </message>
    <message>
        <source>the device disappeared</source>
        <translation>enheten försvann</translation>
    </message>
    <message>
        <source>the device stopped answering (the other end hung up)</source>
        <translation>enheten slutade svara (andra änden lade på)</translation>
    </message>
    <message>
        <source>permission denied: %1</source>
        <translation>åtkomst nekad: %1</translation>
    </message>
    <message>
        <source>reading from the device failed</source>
        <translation>läsning från enheten misslyckades</translation>
    </message>
    <message>
        <source>writing to the device failed</source>
        <translation>skrivning till enheten misslyckades</translation>
    </message>
</context>
<context>
    <name>SerialLink</name>
    <message>
        <source>%1 at %2 baud</source>
        <translation>%1 med %2 baud</translation>
    </message>
</context>
<context>
    <name>SerialWorker</name>
    <message>
        <source>Opening %1 at %2 baud...</source>
        <translation>Öppnar %1 med %2 baud...</translation>
    </message>
    <message>
        <source>Could not open %1: %2.%3</source>
        <translation>Kunde inte öppna %1: %2.%3</translation>
    </message>
    <message>
        <source>Port %1 open at %2 baud.</source>
        <translation>Port %1 öppen med %2 baud.</translation>
    </message>
    <message>
        <source>Port %1 closed.</source>
        <translation>Port %1 stängd.</translation>
    </message>
    <message>
        <source>Connection to %1 lost (%2). Reconnecting in %3 (attempt %4)...</source>
        <translation>Anslutningen till %1 förlorad (%2). Ansluter igen om %3 (försök %4)...</translation>
    </message>
    <message>
        <source>Reconnected to %1 at %2 baud.</source>
        <translation>Återansluten till %1 med %2 baud.</translation>
    </message>
</context>
<context>
    <name>Session</name>
    <message>
        <source>Could not start the simulated robot: %1</source>
        <translation>Kunde inte starta den simulerade roboten: %1</translation>
    </message>
    <message>
        <source>Not connected.</source>
        <translation>Inte ansluten.</translation>
    </message>
    <message>
        <source>link lost</source>
        <translation>länken förlorad</translation>
    </message>
    <message>
        <source>this link does not send to a robot.</source>
        <translation>denna länk skickar inte till någon robot.</translation>
    </message>
    <message>
        <source>not connected to a robot.</source>
        <translation>inte ansluten till någon robot.</translation>
    </message>
    <message>
        <source>the link is not open.</source>
        <translation>länken är inte öppen.</translation>
    </message>
    <message>
        <source>the robot reports autonomous mode; set its switch to manual to drive.</source>
        <translation>roboten rapporterar autonomt läge; ställ omkopplaren på manuellt för att köra.</translation>
    </message>
</context>
<context>
    <name>SessionList</name>
    <message>
        <source>Replay</source>
        <translation>Uppspelning</translation>
    </message>
    <message>
        <source>Compare runs</source>
        <translation>Jämför körningar</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Ta bort</translation>
    </message>
    <message>
        <source>Undo delete</source>
        <translation>Ångra</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Uppdatera</translation>
    </message>
    <message>
        <source>Select two or more sessions (Ctrl+click) to see their runs side by side</source>
        <translation>Välj två eller fler sessioner (Ctrl+klick) för att se deras körningar sida vid sida</translation>
    </message>
    <message>
        <source>Nothing deleted in this window yet</source>
        <translation>Inget borttaget i detta fönster än</translation>
    </message>
    <message>
        <source>Put %1 back from the trash</source>
        <translation>Lägg tillbaka %1 från papperskorgen</translation>
    </message>
    <message>
        <source>Recording is off.</source>
        <translation>Inspelningen är avstängd.</translation>
    </message>
    <message>
        <source>Sessions in %1</source>
        <translation>Sessioner i %1</translation>
    </message>
    <message>
        <source>Note not kept: %1</source>
        <translation>Anteckningen sparades inte: %1</translation>
    </message>
    <message>
        <source>Note of %1 removed.</source>
        <translation>Anteckningen för %1 borttagen.</translation>
    </message>
    <message>
        <source>Note kept beside %1.</source>
        <translation>Anteckningen sparad bredvid %1.</translation>
    </message>
    <message>
        <source>%1 is a sample that comes with the station; it cannot be deleted.</source>
        <translation>%1 är ett exempel som följer med stationen; det kan inte tas bort.</translation>
    </message>
    <message>
        <source>%1 is being recorded now; close the link to delete it.</source>
        <translation>%1 spelas in nu; stäng länken för att ta bort den.</translation>
    </message>
    <message>
        <source>%1 is not listed here.</source>
        <translation>%1 finns inte i listan.</translation>
    </message>
    <message>
        <source>%1 Nothing deleted.</source>
        <translation>%1 Inget borttaget.</translation>
    </message>
    <message>
        <source>Moved %1 to the trash (Undo puts it back).</source>
        <translation>Flyttade %1 till papperskorgen (Ångra lägger tillbaka den).</translation>
    </message>
    <message>
        <source>%1 (not a recording, %2)</source>
        <translation>%1 (ingen inspelning, %2)</translation>
    </message>
    <message>
        <source>%1, recorded %2, %3 long (%4)</source>
        <translation>%1, inspelad %2, %3 lång (%4)</translation>
    </message>
    <message>
        <source>Delete for good?</source>
        <translation>Ta bort för gott?</translation>
    </message>
    <message>
        <source>There is no trash for the session folder on this system, so deleting cannot be undone. Delete for good:

%1</source>
        <translation>Det finns ingen papperskorg för sessionsmappen på detta system, så borttagningen kan inte ångras. Ta bort för gott:

%1</translation>
    </message>
    <message>
        <source>Delete for good</source>
        <translation>Ta bort för gott</translation>
    </message>
    <message>
        <source>Nothing deleted.</source>
        <translation>Inget borttaget.</translation>
    </message>
    <message>
        <source>Deleted %1 for good.</source>
        <translation>Tog bort %1 för gott.</translation>
    </message>
    <message>
        <source>Put %1 back.</source>
        <translation>Lade tillbaka %1.</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Avbryt</translation>
    </message>
</context>
<context>
    <name>SessionNote</name>
    <message>
        <source>note file of %1, more than a note holds (%2): not shown</source>
        <translation>anteckningsfilen för %1, mer än en anteckning rymmer (%2): visas inte</translation>
    </message>
    <message>
        <source>cannot read the note: %1</source>
        <translation>kan inte läsa anteckningen: %1</translation>
    </message>
    <message>
        <source>cannot remove the note file %1</source>
        <translation>kan inte ta bort anteckningsfilen %1</translation>
    </message>
    <message>
        <source>The note is %1; a note holds %2. Shorten it (or keep long text in a file of its own).</source>
        <translation>Anteckningen är %1; en anteckning rymmer %2. Korta den (eller spara lång text i en egen fil).</translation>
    </message>
    <message>
        <source>cannot store the note beside %1: %2</source>
        <translation>kan inte spara anteckningen bredvid %1: %2</translation>
    </message>
</context>
<context>
    <name>SessionRecorder</name>
    <message>
        <source>cannot write %1</source>
        <translation>kan inte skriva %1</translation>
    </message>
    <message>
        <source>cannot create the session folder %1</source>
        <translation>kan inte skapa sessionsmappen %1</translation>
    </message>
    <message>
        <source>cannot create %1</source>
        <translation>kan inte skapa %1</translation>
    </message>
    <message>
        <source>cannot record this link: %1</source>
        <translation>kan inte spela in denna länk: %1</translation>
    </message>
    <message>
        <source>too many sessions named %1</source>
        <translation>för många sessioner med namnet %1</translation>
    </message>
</context>
<context>
    <name>SessionResult</name>
    <message>
        <source>incomplete</source>
        <translation>ofullständigt</translation>
    </message>
    <message>
        <source>completed</source>
        <translation>fullföljt</translation>
    </message>
    <message>
        <source>over time</source>
        <translation>över tiden</translation>
    </message>
    <message>
        <source>finished without delivery</source>
        <translation>avslutat utan leverans</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>avbrutet</translation>
    </message>
    <message>
        <source>manual</source>
        <translation>manuellt</translation>
    </message>
    <message>
        <source>autonomous</source>
        <translation>autonomt</translation>
    </message>
    <message>
        <source>not started</source>
        <translation>inte startat</translation>
    </message>
    <message>
        <source>no robot messages</source>
        <translation>inga robotmeddelanden</translation>
    </message>
    <message>
        <source>RMS %1 mm</source>
        <translation>RMS %1 mm</translation>
    </message>
    <message>
        <source>Driven by hand (manual mode).</source>
        <translation>Körd för hand (manuellt läge).</translation>
    </message>
    <message>
        <source>Autonomous, started %1 s into the session.</source>
        <translation>Autonomt, startat %1 s in i sessionen.</translation>
    </message>
    <message>
        <source>Autonomous mode, the start button not pressed.</source>
        <translation>Autonomt läge, startknappen inte tryckt.</translation>
    </message>
    <message>
        <source>The robot reported no mode.</source>
        <translation>Roboten rapporterade inget läge.</translation>
    </message>
    <message>
        <source>Mission: %1 (%2).</source>
        <translation>Uppdrag: %1 (%2).</translation>
    </message>
    <message>
        <source>Regulator: %1 (the last reported).</source>
        <translation>Reglering: %1 (den senast rapporterade).</translation>
    </message>
    <message>
        <source>The regulator settings were not reported.</source>
        <translation>Reglerparametrarna rapporterades inte.</translation>
    </message>
    <message>
        <source>Wall following: %1.</source>
        <translation>Väggföljning: %1.</translation>
    </message>
</context>
<context>
    <name>SessionTableModel</name>
    <message>
        <source>(not a recording)</source>
        <translation>(ingen inspelning)</translation>
    </message>
    <message>
        <source>%1 (recording)</source>
        <translation>%1 (spelas in)</translation>
    </message>
    <message>
        <source>%1 (sample)</source>
        <translation>%1 (exempel)</translation>
    </message>
    <message>
        <source>(recording)</source>
        <translation>(spelas in)</translation>
    </message>
    <message>
        <source>(note not shown)</source>
        <translation>(anteckningen visas inte)</translation>
    </message>
    <message>
        <source>none</source>
        <translation>ingen</translation>
    </message>
    <message>
        <source>A sample that comes with the station: it has no note.</source>
        <translation>Ett exempel som följer med stationen: det har ingen anteckning.</translation>
    </message>
    <message>
        <source>No note yet: double-click or press F2 to write one.</source>
        <translation>Ingen anteckning än: dubbelklicka eller tryck F2 för att skriva en.</translation>
    </message>
    <message>
        <source>started</source>
        <translation>startad</translation>
    </message>
    <message>
        <source>length</source>
        <translation>längd</translation>
    </message>
    <message>
        <source>size</source>
        <translation>storlek</translation>
    </message>
    <message>
        <source>link</source>
        <translation>länk</translation>
    </message>
    <message>
        <source>result</source>
        <translation>resultat</translation>
    </message>
    <message>
        <source>note</source>
        <translation>anteckning</translation>
    </message>
    <message>
        <source>damage</source>
        <translation>skada</translation>
    </message>
    <message>
        <source>file</source>
        <translation>fil</translation>
    </message>
    <message>
        <source>How the session ended, its score and the regulator settings in force</source>
        <translation>Hur sessionen slutade, dess poäng och gällande reglerparametrar</translation>
    </message>
    <message>
        <source>Your note, kept beside the recording: double-click or F2 to edit</source>
        <translation>Din anteckning, sparad bredvid inspelningen: dubbelklicka eller F2 för att redigera</translation>
    </message>
</context>
<context>
    <name>SessionTrash</name>
    <message>
        <source>There is no trash for %1 on this system.</source>
        <translation>Det finns ingen papperskorg för %1 på detta system.</translation>
    </message>
    <message>
        <source>%1 could not go to the trash and stayed.</source>
        <translation>%1 kunde inte flyttas till papperskorgen och blev kvar.</translation>
    </message>
    <message>
        <source>%1 exists again</source>
        <translation>%1 finns redan igen</translation>
    </message>
    <message>
        <source>%1 is no longer in the trash</source>
        <translation>%1 finns inte längre i papperskorgen</translation>
    </message>
    <message>
        <source>Could not put everything back: %1.</source>
        <translation>Kunde inte lägga tillbaka allt: %1.</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>Could not delete %1.</source>
        <translation>Kunde inte ta bort %1.</translation>
    </message>
</context>
<context>
    <name>SimControls</name>
    <message>
        <source>Press start button</source>
        <translation>Tryck på startknappen</translation>
    </message>
    <message>
        <source>Reset robot</source>
        <translation>Återställ roboten</translation>
    </message>
    <message>
        <source>autonomous</source>
        <translation>autonomt</translation>
    </message>
    <message>
        <source>manual</source>
        <translation>manuellt</translation>
    </message>
    <message>
        <source>Mode switch:</source>
        <translation>Omkopplare:</translation>
    </message>
    <message>
        <source>Simulated robot in maze %1: mission ended (%2).</source>
        <translation>Simulerad robot i labyrint %1: uppdraget slut (%2).</translation>
    </message>
    <message>
        <source>Simulated robot in maze %1: mission state %2.</source>
        <translation>Simulerad robot i labyrint %1: tillstånd %2.</translation>
    </message>
    <message>
        <source>Simulated robot in maze %1.</source>
        <translation>Simulerad robot i labyrint %1.</translation>
    </message>
    <message>
        <source>Open the simulated robot to use these controls.</source>
        <translation>Öppna den simulerade roboten för att använda dessa kontroller.</translation>
    </message>
</context>
<context>
    <name>SimLink</name>
    <message>
        <source>cannot read %1</source>
        <translation>kan inte läsa %1</translation>
    </message>
    <message>
        <source>simulated robot in %1</source>
        <translation>simulerad robot i %1</translation>
    </message>
</context>
<context>
    <name>SimWorker</name>
    <message>
        <source>The simulated robot could not start: %1</source>
        <translation>Den simulerade roboten kunde inte starta: %1</translation>
    </message>
    <message>
        <source>Simulated robot running in maze %1.</source>
        <translation>Simulerad robot kör i labyrint %1.</translation>
    </message>
    <message>
        <source>Simulated robot stopped.</source>
        <translation>Simulerad robot stoppad.</translation>
    </message>
</context>
<context>
    <name>StartButtonStep</name>
    <message>
        <source>Start button and mode switch</source>
        <translation>Startknapp och lägesomkopplare</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Put the robot on a stand with its wheels free and press Start.</source>
        <translation>Ställ roboten på ett stöd med hjulen fria och tryck Start.</translation>
    </message>
    <message>
        <source>Put the mode switch on &lt;b&gt;manual&lt;/b&gt;.</source>
        <translation>Ställ lägesomkopplaren på &lt;b&gt;manuellt&lt;/b&gt;.</translation>
    </message>
    <message>
        <source>Put the mode switch on &lt;b&gt;autonomous&lt;/b&gt;. Do not touch the start button.</source>
        <translation>Ställ lägesomkopplaren på &lt;b&gt;autonomt&lt;/b&gt;. Rör inte startknappen.</translation>
    </message>
    <message>
        <source>Wait: do not touch the start button.</source>
        <translation>Vänta: rör inte startknappen.</translation>
    </message>
    <message>
        <source>Press the &lt;b&gt;start button&lt;/b&gt;.</source>
        <translation>Tryck på &lt;b&gt;startknappen&lt;/b&gt;.</translation>
    </message>
    <message>
        <source>Put the mode switch back on &lt;b&gt;manual&lt;/b&gt;.</source>
        <translation>Ställ tillbaka lägesomkopplaren på &lt;b&gt;manuellt&lt;/b&gt;.</translation>
    </message>
    <message>
        <source>The switch has not been reported yet.</source>
        <translation>Omkopplaren har inte rapporterats än.</translation>
    </message>
    <message>
        <source>The robot reports: autonomous.</source>
        <translation>Roboten rapporterar: autonomt.</translation>
    </message>
    <message>
        <source>The robot reports: manual.</source>
        <translation>Roboten rapporterar: manuellt.</translation>
    </message>
</context>
<context>
    <name>TapeStep</name>
    <message>
        <source>Tape</source>
        <translation>Tejp</translation>
    </message>
    <message>
        <source>Tape under the sensor: calibrate</source>
        <translation>Tejp under sensorn: kalibrera</translation>
    </message>
    <message>
        <source>On the floor: calibrate</source>
        <translation>På golvet: kalibrera</translation>
    </message>
    <message>
        <source>Hold the black tape under the reflectance sensor and press the first button; then put the robot on the white floor and press the second. The threshold is set halfway between the two readings.</source>
        <translation>Håll den svarta tejpen under reflexsensorn och tryck på den första knappen; ställ sedan roboten på det vita golvet och tryck på den andra. Tröskeln sätts mitt emellan de två värdena.</translation>
    </message>
    <message>
        <source>Latest reading of the tape sensor: %1 of 255</source>
        <translation>Tejpsensorns senaste värde: %1 av 255</translation>
    </message>
    <message>
        <source>No reading of the tape sensor yet.</source>
        <translation>Inget värde från tejpsensorn än.</translation>
    </message>
    <message>
        <source>the sensor unit did not answer calibrate_tape_sensor with its reading</source>
        <translation>sensorenheten svarade inte på calibrate_tape_sensor med sitt värde</translation>
    </message>
</context>
<context>
    <name>TeleopController</name>
    <message>
        <source>drive %1 while held (map or pad focused)</source>
        <translation>kör %1 medan den hålls (kartan eller styrplattan har fokus)</translation>
    </message>
    <message>
        <source>W or Up</source>
        <translation>W eller Upp</translation>
    </message>
    <message>
        <source>S or Down</source>
        <translation>S eller Ned</translation>
    </message>
    <message>
        <source>A or Left</source>
        <translation>A eller Vänster</translation>
    </message>
    <message>
        <source>D or Right</source>
        <translation>D eller Höger</translation>
    </message>
    <message>
        <source>Q</source>
        <translation>Q</translation>
    </message>
    <message>
        <source>E</source>
        <translation>E</translation>
    </message>
    <message>
        <source>Esc</source>
        <translation>Esc</translation>
    </message>
    <message>
        <source>Stop: stop sending and send the robot a stop (anywhere in the window)</source>
        <translation>Stopp: sluta skicka och skicka ett stopp till roboten (var som helst i fönstret)</translation>
    </message>
    <message>
        <source>Space</source>
        <translation>Mellanslag</translation>
    </message>
    <message>
        <source>Stop (map or pad focused; elsewhere Space is the widget&apos;s)</source>
        <translation>Stopp (kartan eller styrplattan har fokus; annars hör Mellanslag till kontrollen)</translation>
    </message>
    <message>
        <source>Tab / Shift+Tab</source>
        <translation>Tab / Skift+Tab</translation>
    </message>
    <message>
        <source>next / previous control; click the map or the pad to drive</source>
        <translation>nästa / föregående kontroll; klicka på kartan eller styrplattan för att köra</translation>
    </message>
</context>
<context>
    <name>TeleopPad</name>
    <message>
        <source>Click here or on the map (or Tab here) to drive with the keys.</source>
        <translation>Klicka här eller på kartan (eller Tab hit) för att köra med tangenterna.</translation>
    </message>
    <message>
        <source>Q
fwd left</source>
        <translation>Q
fram vänster</translation>
    </message>
    <message>
        <source>W
forward</source>
        <translation>W
framåt</translation>
    </message>
    <message>
        <source>E
fwd right</source>
        <translation>E
fram höger</translation>
    </message>
    <message>
        <source>A
rotate left</source>
        <translation>A
rotera v.</translation>
    </message>
    <message>
        <source>S
backward</source>
        <translation>S
bakåt</translation>
    </message>
    <message>
        <source>D
rotate right</source>
        <translation>D
rotera h.</translation>
    </message>
    <message>
        <source>Stop sending and send the robot a stop</source>
        <translation>Sluta skicka och skicka ett stopp till roboten</translation>
    </message>
    <message>
        <source>STOP (Space / Esc)</source>
        <translation>STOPP (Mellanslag / Esc)</translation>
    </message>
    <message>
        <source>STOP
Space / Esc</source>
        <translation>STOPP
Mellanslag / Esc</translation>
    </message>
    <message>
        <source>Driving disabled: %1</source>
        <translation>Körning avstängd: %1</translation>
    </message>
    <message>
        <source>Driving: %1 (20 commands a second while held).</source>
        <translation>Kör: %1 (20 kommandon i sekunden medan den hålls).</translation>
    </message>
    <message>
        <source>Keys drive: hold W A S D Q E or the arrows. Space or Esc stops.</source>
        <translation>Tangenterna kör: håll W A S D Q E eller pilarna. Mellanslag eller Esc stoppar.</translation>
    </message>
    <message>
        <source>Keys do not drive now: click the map or this pad first. Esc stops.</source>
        <translation>Tangenterna kör inte nu: klicka först på kartan eller styrplattan. Esc stoppar.</translation>
    </message>
</context>
<context>
    <name>TestRunView</name>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>at</source>
        <translation>vid</translation>
    </message>
    <message>
        <source>length</source>
        <translation>längd</translation>
    </message>
    <message>
        <source>RMS</source>
        <translation>RMS</translation>
    </message>
    <message>
        <source>peak</source>
        <translation>topp</translation>
    </message>
    <message>
        <source>crossings/m</source>
        <translation>passager/m</translation>
    </message>
    <message>
        <source>settings</source>
        <translation>inställningar</translation>
    </message>
    <message>
        <source>Zero crossings of the error per metre: how often the robot swung across the line</source>
        <translation>Felets nollgenomgångar per meter: hur ofta roboten svängde över linjen</translation>
    </message>
    <message>
        <source>Root mean square of the regulator&apos;s error e = xv - xh on the straight</source>
        <translation>Kvadratiskt medelvärde (RMS) av reglerfelet e = xv - xh på raksträckan</translation>
    </message>
    <message>
        <source>-</source>
        <translation>-</translation>
    </message>
    <message>
        <source>not reported</source>
        <translation>ej rapporterat</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>No straight scored yet: the score of each straight shows when the robot leaves it (autonomous mode).</source>
        <translation>Ingen raksträcka bedömd än: varje raksträckas resultat visas när roboten lämnar den (autonomt läge).</translation>
    </message>
</context>
<context>
    <name>TuningField</name>
    <message>
        <source>Send</source>
        <translation>Skicka</translation>
    </message>
    <message>
        <source>≠ robot</source>
        <translation>≠ robot</translation>
    </message>
    <message>
        <source>robot: unknown</source>
        <translation>robot: okänt</translation>
    </message>
    <message>
        <source>recorded at the replay&apos;s clock</source>
        <translation>inspelat vid uppspelningens klocka</translation>
    </message>
    <message>
        <source>not reported yet in the recording</source>
        <translation>inte rapporterat än i inspelningen</translation>
    </message>
    <message>
        <source>A replay shows the recording&apos;s value at the replay&apos;s clock</source>
        <translation>En uppspelning visar inspelningens värde vid uppspelningens klocka</translation>
    </message>
    <message>
        <source>%1 is typed; the robot runs %2. Send to change it.</source>
        <translation>%1 är inskrivet; roboten kör %2. Skicka för att ändra.</translation>
    </message>
</context>
<context>
    <name>TuningInput</name>
    <message>
        <source>Enter a gain: a multiple of %1 from 0 to %2.</source>
        <translation>Ange en förstärkning: en multipel av %1 från 0 till %2.</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a whole number.</source>
        <translation>&quot;%1&quot; är inget heltal.</translation>
    </message>
    <message>
        <source>Out of range: the gain must be from 0 to %1.</source>
        <translation>Utanför intervallet: förstärkningen måste vara från 0 till %1.</translation>
    </message>
    <message>
        <source>Not a multiple of %1: try %2 or %3.</source>
        <translation>Ingen multipel av %1: prova %2 eller %3.</translation>
    </message>
    <message>
        <source>sends byte %1</source>
        <translation>skickar byte %1</translation>
    </message>
    <message>
        <source>Enter a trim from %1 to %2.</source>
        <translation>Ange ett motortrim från %1 till %2.</translation>
    </message>
    <message>
        <source>Out of range: the trim must be from %1 to %2.</source>
        <translation>Utanför intervallet: trimmet måste vara från %1 till %2.</translation>
    </message>
    <message>
        <source>, right motor faster</source>
        <translation>, höger motor snabbare</translation>
    </message>
    <message>
        <source>, left motor faster</source>
        <translation>, vänster motor snabbare</translation>
    </message>
    <message>
        <source>sends %1%2</source>
        <translation>skickar %1%2</translation>
    </message>
</context>
<context>
    <name>TuningPanel</name>
    <message>
        <source>Calibrate tape sensor</source>
        <translation>Kalibrera tejpsensorn</translation>
    </message>
    <message>
        <source>Test run: the regulator&apos;s error on each straight</source>
        <translation>Provkörning: reglerfelet på varje raksträcka</translation>
    </message>
    <message>
        <source>Tuning log: what was sent and what the robot reported</source>
        <translation>Regleringslogg: vad som skickades och vad roboten rapporterade</translation>
    </message>
    <message>
        <source>Place the robot on the floor (not on tape), then press.</source>
        <translation>Ställ roboten på golvet (inte på tejp) och tryck sedan.</translation>
    </message>
    <message>
        <source>KP gain:</source>
        <translation>K_P-värde:</translation>
    </message>
    <message>
        <source>KD gain:</source>
        <translation>K_D-värde:</translation>
    </message>
    <message>
        <source>Motor trim:</source>
        <translation>Motortrim:</translation>
    </message>
    <message>
        <source>Gain sets</source>
        <translation>Parameteruppsättningar</translation>
    </message>
    <message>
        <source>robot: %1</source>
        <translation>robot: %1</translation>
    </message>
    <message>
        <source>Sent &quot;%1&quot; (%2); waiting for the robot&apos;s report...</source>
        <translation>Skickade &quot;%1&quot; (%2); väntar på robotens rapport...</translation>
    </message>
    <message>
        <source>The robot runs &quot;%1&quot;: %2 (read back).</source>
        <translation>Roboten kör &quot;%1&quot;: %2 (återläst).</translation>
    </message>
    <message>
        <source>&quot;%1&quot; not confirmed: no report from the robot within %2 s.</source>
        <translation>&quot;%1&quot; inte bekräftat: ingen rapport från roboten inom %2 s.</translation>
    </message>
    <message>
        <source>&quot;%1&quot; not confirmed: the robot reports %2, not %3.</source>
        <translation>&quot;%1&quot; inte bekräftat: roboten rapporterar %2, inte %3.</translation>
    </message>
</context>
<context>
    <name>ronny::gamepad</name>
    <message>
        <source>the right shoulder button (RB, R1, R)</source>
        <translation>höger axelknapp (RB, R1, R)</translation>
    </message>
    <message>
        <source>the right face button (B, circle, A)</source>
        <translation>höger frontknapp (B, cirkel, A)</translation>
    </message>
</context>
</TS>
