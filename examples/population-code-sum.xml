<?xml version="1.0" encoding="UTF-8"?>
<fgcontrol-setup formatVersion="1" application="FGControl 0.1.0" setupUid="5b0f3a55-6f0e-4c1b-9b9e-000000000002" rootId="1000011" dataRevision="a9bda7df-0ed2-4e3f-978c-3910407e8174">
 <object type="FactorGraph" name="population code sum" id="1000012">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="A" id="1000013">
   <section class="Node">
    <point name="position" x="-160" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">12</int>
    <bool name="observed">false</bool>
    <doubles name="evidence">0.011108996538242306 0.049787068367863944 0.22313016014842982 1 0.22313016014842982 0.049787068367863944 0.011108996538242306 0.0024787521766663585 0.0005530843701478336 0.00012340980408667956 0.0005530843701478336 0.0024787521766663585</doubles>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="B" id="1000014">
   <section class="Node">
    <point name="position" x="160" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">12</int>
    <bool name="observed">false</bool>
    <doubles name="evidence">0.0005530843701478336 0.0024787521766663585 0.011108996538242306 0.049787068367863944 0.22313016014842982 1 0.22313016014842982 0.049787068367863944 0.011108996538242306 0.0024787521766663585 0.0005530843701478336 0.00012340980408667956</doubles>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="C" id="1000015">
   <section class="Node">
    <point name="position" x="0" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">12</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="FactorNode" name="C = A + B" id="1000016">
   <section class="Node">
    <point name="position" x="0" y="90"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000013"/>
    <reference name="variable1" id="1000014"/>
    <reference name="variable2" id="1000015"/>
    <ints name="shape">12 12 12</ints>
    <bool name="cpd">true</bool>
   </section>
  </object>
 </object>
 <gui/>
</fgcontrol-setup>
