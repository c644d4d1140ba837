<additional>
  <tlLogic id="J1" type="actuated" programID="ecodrive" offset="0">
    <param key="detector-gap" value="2.0" />
    <param key="max-gap" value="3.0" />
    <phase duration="58" minDur="44" maxDur="72" state="rrrGGGrrrrGGGr" />
    <phase duration="4" state="rrryyyrrrryyyr" />
    <phase duration="2" state="rrrrrrrrrrrrrr" />
    <phase duration="11" minDur="8" maxDur="14" state="rrrrrrGrrrrrrG" />
    <phase duration="4" state="rrrrrryrrrrrry" />
    <phase duration="2" state="rrrrrrrrrrrrrr" />
    <phase duration="28" minDur="18" maxDur="38" state="GGgrrrrGGgrrrr" />
    <phase duration="4" state="yyyrrrryyyrrrr" />
    <phase duration="2" state="rrrrrrrrrrrrrr" />
  </tlLogic>
  <tlLogic id="J2" type="actuated" programID="ecodrive" offset="37">
    <param key="detector-gap" value="2.0" />
    <param key="max-gap" value="3.0" />
    <phase duration="62" minDur="48" maxDur="76" state="rrrGGGrrrrGGGr" />
    <phase duration="4" state="rrryyyrrrryyyr" />
    <phase duration="2" state="rrrrrrrrrrrrrr" />
    <phase duration="12" minDur="8" maxDur="16" state="rrrrrrGrrrrrrG" />
    <phase duration="4" state="rrrrrryrrrrrry" />
    <phase duration="2" state="rrrrrrrrrrrrrr" />
    <phase duration="30" minDur="20" maxDur="40" state="GGgrrrrGGgrrrr" />
    <phase duration="4" state="yyyrrrryyyrrrr" />
    <phase duration="2" state="rrrrrrrrrrrrrr" />
  </tlLogic>
  <tlLogic id="J3" type="actuated" programID="ecodrive" offset="81">
    <param key="detector-gap" value="2.0" />
    <param key="max-gap" value="3.0" />
    <phase duration="63" minDur="50" maxDur="76" state="rrrGGGrrrrGGGr" />
    <phase duration="4" state="rrryyyrrrryyyr" />
    <phase duration="2" state="rrrrrrrrrrrrrr" />
    <phase duration="12" minDur="8" maxDur="16" state="rrrrrrGrrrrrrG" />
    <phase duration="4" state="rrrrrryrrrrrry" />
    <phase duration="2" state="rrrrrrrrrrrrrr" />
    <phase duration="29" minDur="20" maxDur="38" state="GGgrrrrGGgrrrr" />
    <phase duration="4" state="yyyrrrryyyrrrr" />
    <phase duration="2" state="rrrrrrrrrrrrrr" />
  </tlLogic>
  <tlLogic id="J4" type="actuated" programID="ecodrive" offset="12">
    <param key="detector-gap" value="2.0" />
    <param key="max-gap" value="3.0" />
    <phase duration="57" minDur="44" maxDur="70" state="rrrGGGrrrrGGGr" />
    <phase duration="4" state="rrryyyrrrryyyr" />
    <phase duration="2" state="rrrrrrrrrrrrrr" />
    <phase duration="11" minDur="8" maxDur="14" state="rrrrrrGrrrrrrG" />
    <phase duration="4" state="rrrrrryrrrrrry" />
    <phase duration="2" state="rrrrrrrrrrrrrr" />
    <phase duration="27" minDur="18" maxDur="36" state="GGgrrrrGGgrrrr" />
    <phase duration="4" state="yyyrrrryyyrrrr" />
    <phase duration="2" state="rrrrrrrrrrrrrr" />
  </tlLogic>
  <tlLogic id="J5" type="actuated" programID="ecodrive" offset="58">
    <param key="detector-gap" value="2.0" />
    <param key="max-gap" value="3.0" />
    <phase duration="65" minDur="52" maxDur="78" state="rrrGGGrrrrGGGr" />
    <phase duration="4" state="rrryyyrrrryyyr" />
    <phase duration="2" state="rrrrrrrrrrrrrr" />
    <phase duration="13" minDur="10" maxDur="16" state="rrrrrrGrrrrrrG" />
    <phase duration="4" state="rrrrrryrrrrrry" />
    <phase duration="2" state="rrrrrrrrrrrrrr" />
    <phase duration="30" minDur="22" maxDur="38" state="GGgrrrrGGgrrrr" />
    <phase duration="4" state="yyyrrrryyyrrrr" />
    <phase duration="2" state="rrrrrrrrrrrrrr" />
  </tlLogic>
  <tlLogic id="J6" type="actuated" programID="ecodrive" offset="95">
    <param key="detector-gap" value="2.0" />
    <param key="max-gap" value="3.0" />
    <phase duration="59" minDur="46" maxDur="72" state="rrrGGGrrrrGGGr" />
    <phase duration="4" state="rrryyyrrrryyyr" />
    <phase duration="2" state="rrrrrrrrrrrrrr" />
    <phase duration="11" minDur="8" maxDur="14" state="rrrrrrGrrrrrrG" />
    <phase duration="4" state="rrrrrryrrrrrry" />
    <phase duration="2" state="rrrrrrrrrrrrrr" />
    <phase duration="28" minDur="18" maxDur="38" state="GGgrrrrGGgrrrr" />
    <phase duration="4" state="yyyrrrryyyrrrr" />
    <phase duration="2" state="rrrrrrrrrrrrrr" />
  </tlLogic>
  <tlLogic id="J7" type="actuated" programID="ecodrive" offset="23">
    <param key="detector-gap" value="2.0" />
    <param key="max-gap" value="3.0" />
    <phase duration="61" minDur="48" maxDur="74" state="rrrGGGrrrrGGGr" />
    <phase duration="4" state="rrryyyrrrryyyr" />
    <phase duration="2" state="rrrrrrrrrrrrrr" />
    <phase duration="12" minDur="8" maxDur="16" state="rrrrrrGrrrrrrG" />
    <phase duration="4" state="rrrrrryrrrrrry" />
    <phase duration="2" state="rrrrrrrrrrrrrr" />
    <phase duration="30" minDur="20" maxDur="40" state="GGgrrrrGGgrrrr" />
    <phase duration="4" state="yyyrrrryyyrrrr" />
    <phase duration="2" state="rrrrrrrrrrrrrr" />
  </tlLogic>
  <tlLogic id="J8" type="actuated" programID="ecodrive" offset="66">
    <param key="detector-gap" value="2.0" />
    <param key="max-gap" value="3.0" />
    <phase duration="58" minDur="44" maxDur="72" state="rrrGGGrrrrGGGr" />
    <phase duration="4" state="rrryyyrrrryyyr" />
    <phase duration="2" state="rrrrrrrrrrrrrr" />
    <phase duration="11" minDur="8" maxDur="14" state="rrrrrrGrrrrrrG" />
    <phase duration="4" state="rrrrrryrrrrrry" />
    <phase duration="2" state="rrrrrrrrrrrrrr" />
    <phase duration="28" minDur="18" maxDur="38" state="GGgrrrrGGgrrrr" />
    <phase duration="4" state="yyyrrrryyyrrrr" />
    <phase duration="2" state="rrrrrrrrrrrrrr" />
  </tlLogic>
</additional>